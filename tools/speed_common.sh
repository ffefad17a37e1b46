# Helpers the speed scripts share (sourced by tools/speed_report.sh, speed_math.sh,
# speed_lean.sh). Expects $build (a build dir with tools/render and tools/imgdiff) and, for the
# knob scenes, $nori, $work and $ref_spp.
# Usage: source "$here/tools/speed_common.sh" (run on its own it only answers --help).

if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
  speed_common_usage() { sed -n '1,/^$/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
  case "${1:-}" in -h|--help) speed_common_usage; exit 0 ;; esac
  { echo "speed_common.sh: a library the speed scripts source, not a command"; speed_common_usage; } >&2
  exit 2
fi

# Arithmetic on floats (awk: no dependency beyond the base system).
calc() { awk "BEGIN { print $1 }"; }
# Median of the arguments (numbers; the mean of the middle two for an even count).
median() {
  printf "%s\n" "$@" | sort -g |
      awk '{ v[NR] = $1 } END { print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
# relMSE of image $1 against $2.
relmse() { "$build/tools/imgdiff" "$1" "$2" | awk '$1=="all"{print $4}'; }

# The accuracy-versus-time scenes: Nori's cbox, veach and table at reduced resolution, with
# references WORK/NAME-ref.exr (path_mis, REF_SPP spp, seed 999), rendered when missing.
knob_scenes=(cbox veach table)
declare -A knob_xml knob_res
knob_scene_table() {
  knob_xml[cbox]=$nori/scenes/pa5/cbox/cbox_mis.xml; knob_res[cbox]=160x120
  knob_xml[veach]=$nori/scenes/pa5/veach_mi/veach_mis.xml; knob_res[veach]=192x128
  knob_xml[table]=$nori/scenes/pa5/table/table_mis.xml; knob_res[table]=160x120
  local s
  for s in "${knob_scenes[@]}"; do
    [ -f "$work/$s-ref.exr" ] || "$build/tools/render" -q --seed 999 --spp "$ref_spp" --resolution "${knob_res[$s]}" \
        "${knob_xml[$s]}" --output "$work/$s-ref.exr" >/dev/null
  done
}
