// imgdiff: error metrics between two images (EXR or PNG) of the same size.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "core/error.h"
#include "core/image.h"
#include "core/image_metrics.h"

int main(int argc, char** argv) {
  CLI::App app{"Compare an image against a reference: MSE, RMSE, relMSE, MAPE, max error, PSNR."};
  std::string test, reference, metric = "rmse";
  double threshold = -1;
  int blur = 0;
  app.add_option("test", test, "image to check (.exr or .png)")->required();
  app.add_option("reference", reference, "reference image (.exr or .png)")->required();
  app.add_option("--metric", metric, "metric compared with --threshold: mse rmse relmse mape max")
      ->check(CLI::IsMember({"mse", "rmse", "relmse", "mape", "max"}));
  app.add_option("--threshold", threshold, "exit 1 when the chosen metric exceeds this");
  std::string sideBySide;
  int shrink = 1;
  bool clamp = false;
  app.add_flag("--clamp", clamp, "clamp both images to [0, 1] first (for 8-bit references)");
  app.add_option("--side-by-side", sideBySide, "write a PNG: test | reference | 4x |difference|");
  app.add_option("--shrink", shrink, "box-filter the side-by-side PNG down by this integer factor")->check(CLI::PositiveNumber);
  app.add_option("--blur", blur, "also print the mean |difference| after KxK box filtering")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    wf::Image a = wf::ReadImage(test), b = wf::ReadImage(reference);
    if (clamp)
      for (wf::Image* im : {&a, &b})
        for (size_t i = 0; i < im->PixelCount() * 3; ++i) im->Data()[i] = std::min(std::max(im->Data()[i], 0.0f), 1.0f);
    const wf::ImageMetrics m = wf::CompareImages(a, b);
    std::printf("%-6s %12s %12s %12s %12s %12s %9s %12s %12s\n", "", "MSE", "RMSE", "relMSE", "MAPE", "max", "PSNR",
                "mean", "mean(ref)");
    const char* names[] = {"r", "g", "b"};
    for (int c = 0; c < 3; ++c) {
      const auto& v = m.channel[size_t(c)];
      std::printf("%-6s %12.6g %12.6g %12.6g %12.6g %12.6g %9.3f %12.6g %12.6g\n", names[c], v.mse, v.rmse, v.relMse,
                  v.mape, v.maxError, v.psnr, v.meanTest, v.meanReference);
    }
    const auto& v = m.all;
    std::printf("%-6s %12.6g %12.6g %12.6g %12.6g %12.6g %9.3f %12.6g %12.6g\n", "all", v.mse, v.rmse, v.relMse, v.mape,
                v.maxError, v.psnr, v.meanTest, v.meanReference);
    if (!sideBySide.empty()) {
      // Three panels with a 4-pixel gap: the two images and their magnified difference.
      const int w = a.Width(), h = a.Height(), gap = 4;
      wf::Image out(3 * w + 2 * gap, h, wf::Color3(0.2f));
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const wf::Color3 ta = a.At(x, y), tb = b.At(x, y);
          out.Set(x, y, ta);
          out.Set(w + gap + x, y, tb);
          out.Set(2 * (w + gap) + x, y,
                  wf::Color3(4 * std::fabs(ta.r - tb.r), 4 * std::fabs(ta.g - tb.g), 4 * std::fabs(ta.b - tb.b)));
        }
      if (shrink > 1) {
        wf::Image small(out.Width() / shrink, out.Height() / shrink);
        for (int y = 0; y < small.Height(); ++y)
          for (int x = 0; x < small.Width(); ++x) {
            wf::Color3 sum(0.0f);
            for (int j = 0; j < shrink; ++j)
              for (int i = 0; i < shrink; ++i) sum += out.At(x * shrink + i, y * shrink + j);
            small.Set(x, y, sum / float(shrink * shrink));
          }
        out = small;
      }
      wf::WritePng(sideBySide, out);
    }
    if (blur > 0) std::printf("mean |difference| after %dx%d box filter: %.6g\n", blur, blur, wf::BlurredMeanAbsDifference(a, b, blur));
    const std::map<std::string, double> values = {
        {"mse", v.mse}, {"rmse", v.rmse}, {"relmse", v.relMse}, {"mape", v.mape}, {"max", v.maxError}};
    if (threshold >= 0 && values.at(metric) > threshold) {
      std::printf("FAIL: %s %.6g > %.6g\n", metric.c_str(), values.at(metric), threshold);
      return 1;
    }
  } catch (const wf::Error& e) {
    std::fprintf(stderr, "imgdiff: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
