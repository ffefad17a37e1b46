// Inputs that must be refused with one line before they exhaust the machine or slip through:
// paths that are not regular files (/dev/zero, FIFOs, directories), files over their size
// limit, OBJ coordinates that are not finite numbers (named by line), mesh areas that overflow,
// image headers that ask for more memory than there is, and renders whose film or queues
// cannot fit. Each case is checked for its message as well as for being refused.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/bounded_file.h"
#include "core/error.h"
#include "core/image.h"
#include "core/memory_budget.h"
#include "kernels/render_memory.h"
#include "scene/obj_loader.h"
#include "scene/scene_loader.h"
#include "scene/scene_warnings.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

/// The one-line message of the wf::Error `f` throws ("" and a failure if none).
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "multi-line error: " << m;
    return m;
  }
  ADD_FAILURE() << "no wf::Error thrown";
  return "";
}

#define EXPECT_HAS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

/// A fresh folder below the temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("wf_bounded_" + std::to_string(getpid()) + "_" + std::to_string(n_++))) {
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return (path_ / name).string();
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  static inline int n_ = 0;
  fs::path path_;
};

/// Restores the machine's memory figure when a test that lowered it ends.
struct MemoryLimitScope {
  explicit MemoryLimitScope(uint64_t bytes) { SetMemoryLimit(bytes); }
  ~MemoryLimitScope() { SetMemoryLimit(0); }
};

std::string ObjError(const std::string& text, const Transform& toWorld = Transform()) {
  MeshDesc mesh;
  std::vector<std::string> warnings;
  return ErrorOf([&] { ParseObjMesh(text, "m.obj", toWorld, mesh, warnings); });
}

// ---------------------------------------------------------------- files

TEST(BoundedFile, RefusesWhatIsNotARegularFile) {
  TempDir dir;
  EXPECT_EQ(ErrorOf([] { ReadBoundedFile("/dev/zero", 1 << 20); }), "not a regular file (a character device)");
  EXPECT_EQ(ErrorOf([&] { ReadBoundedFile(dir / "", 1 << 20); }), "Is a directory");
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(ErrorOf([&] { ReadBoundedFile(dir / "fifo", 1 << 20); }), "not a regular file (a FIFO)");  // no hang
  EXPECT_EQ(ErrorOf([&] { ReadBoundedFile(dir / "missing", 1 << 20); }), "No such file or directory");
}

TEST(BoundedFile, RefusesAFileOverItsLimitUnread) {
  TempDir dir;
  const std::string path = dir.Write("big", "");
  fs::resize_file(path, uint64_t(5) << 30);  // sparse: 5 GiB that take no disk
  EXPECT_EQ(ErrorOf([&] { ReadBoundedFile(path, kMaxMeshFileBytes); }), "the file has 5 GB; at most 4 GB are read");
  EXPECT_EQ(ReadBoundedFile(dir.Write("small", "abc"), 3), "abc");
}

TEST(MeshFile, DevZeroAndHugeFilesNameTheMesh) {
  TempDir dir;
  const std::string xml = "<scene><integrator type=\"normals\"/><camera type=\"perspective\"/>"
                          "<mesh type=\"obj\"><string name=\"filename\" value=\"/dev/zero\"/></mesh></scene>";
  EXPECT_HAS(ErrorOf([&] { ParseSceneString(xml, "s.xml", "."); }),
             "cannot read mesh '/dev/zero' (resolved to /dev/zero): not a regular file (a character device)");
  // A mesh that fits the file limit but not this machine's memory (limit lowered for the test).
  const std::string obj = dir.Write("m.obj", std::string(4 << 20, '#'));
  MemoryLimitScope limit(8 << 20);
  MeshDesc mesh;
  std::vector<std::string> warnings;
  EXPECT_EQ(ErrorOf([&] { LoadObjMesh(obj, Transform(), mesh, warnings); }),
            "reading it (4 MB) needs 16 MB; this machine has 8 MB");
}

TEST(SceneFile, MustBeARegularFile) {
  EXPECT_EQ(ErrorOf([] { LoadSceneFile("/dev/zero"); }),
            "/dev/zero: cannot read scene file: not a regular file (a character device)");
}

// ---------------------------------------------------------------- OBJ coordinates

TEST(ObjCoordinates, NonNumbersNameTheirLine) {
  // tinyobjloader alone reads each of these as 0 and renders on.
  EXPECT_EQ(ObjError("v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"), "line 2: 'nan' in a v statement is not a number");
  EXPECT_EQ(ObjError("v 0 0 0\n\nv 1 inf 0\n"), "line 3: 'inf' in a v statement is not a number");
  EXPECT_EQ(ObjError("v 0 0 0\r\nvn 0 0 1e\r\n"), "line 2: '1e' in a vn statement is not a number");
  EXPECT_EQ(ObjError("vt 0x1p3 0\n"), "line 1: '0x1p3' in a vt statement is not a number");
  EXPECT_EQ(ObjError("v 1.5.3 0 0\n"), "line 1: '1.5.3' in a v statement is not a number");
  EXPECT_EQ(ObjError("v 1 2\n"), "line 1: v takes at least 3 coordinates, got 2");
  EXPECT_EQ(ObjError("vn 0 0\n"), "line 1: vn takes 3 coordinates, got 2");
  // Comments after the numbers, other forms of numbers and lone \r line ends are fine.
  EXPECT_EQ(ObjError("v 0 0 0 # a\rv +1 0 0\rv -.5 1e0 0.\rf 1 2 3 4\r"), "line 4: face 1 refers to position 4 of 3");
}

TEST(ObjCoordinates, NonFiniteValuesNameTheirLine) {
  // Numbers that overflow a float, and one tinyobjloader turns into NaN (0 x 10^999).
  EXPECT_EQ(ObjError("v 0 0 0\nv 1e39 0 0\n"), "line 2: position 2 is not finite as a float (inf)");
  EXPECT_HAS(ObjError("v 0 0 0\nv 0 0e999 0\n"), "line 2: position 2 is not finite as a float");
  EXPECT_HAS(ObjError("vn 0 0 1\nvn 0 0 1e39\n"), "line 2: normal 2 is not finite as a float");
  EXPECT_EQ(ObjError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n"), "line 4: normal 1 (0, 0, 0) has zero length");
}

TEST(ObjCoordinates, OverflowAfterTheTransformNamesTheLine) {
  const Transform huge = Transform::Scale({1e30f, 1e30f, 1e30f});
  EXPECT_EQ(ObjError("v 0 0 0\nv 1e10 0 0\nv 0 1 0\nf 1 2 3\n", huge),
            "line 2: position 2 (10000000000, 0, 0) is not finite after the toWorld transform");
  // Finite positions whose triangle area is not: light sampling would divide by it.
  EXPECT_EQ(ObjError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", huge),
            "line 4: face 1: the face's area overflows a float after the toWorld transform");
}

// ---------------------------------------------------------------- images

TEST(ImageFiles, RefuseWhatIsNotARegularFile) {
  TempDir dir;
  ASSERT_EQ(mkfifo((dir / "f.exr").c_str(), 0600), 0);
  EXPECT_HAS(ErrorOf([&] { ReadImage(dir / "f.exr"); }), "not a regular file (a FIFO)");
  EXPECT_HAS(ErrorOf([&] { ReadExrAttributes(dir / "f.exr"); }), "not a regular file (a FIFO)");
}

TEST(ImageFiles, BytesInMemoryReadAsTheFile) {
  TempDir dir;
  Image image(5, 3, Color3(0.25f, 0.5f, 1.0f));
  WriteExr(dir / "a.exr", image, {{"wf.test", "yes"}}, nullptr, ExrCompression::kPiz);
  WritePng(dir / "a.png", image);
  for (const char* name : {"a.exr", "a.png"}) {
    std::ifstream in(dir / name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const ImageFormat format = std::string(name) == "a.exr" ? ImageFormat::kExr : ImageFormat::kPng;
    EXPECT_TRUE(ReadImageBytes(bytes, format, name).BitwiseEqual(ReadImage(dir / name))) << name;
    if (format == ImageFormat::kExr) {
      EXPECT_EQ(ReadExrAttributesBytes(bytes, name).at("wf.test"), "yes");
    }
  }
}

/// The regression inputs kept for image headers (data/fuzz/<format>/).
std::string KeptCase(const std::string& format, const std::string& name) {
  return test::DataDir() + "/fuzz/" + format + "/" + name;
}

TEST(ImageFiles, HeadersAskingForTooMuchAreRefusedBeforeAllocating) {
  // An EXR header of 313 bytes declaring a 1048576x1048576 image: the offset table alone would
  // take 512 MB, and the pixels 16 TB.
  EXPECT_HAS(ErrorOf([] { ReadImage(KeptCase("exr", "huge-data-window.exr")); }),
             "the header declares 65536 pixel chunks, more than the file's remaining 0 bytes can index");
  // A PNG header of 1000000x1000000 pixels.
  EXPECT_HAS(ErrorOf([] { ReadImage(KeptCase("png", "huge-header.png")); }), "the 1000000x1000000 image needs 13.6 TB");
  // A real image, refused when memory is (made) short.
  TempDir dir;
  WriteExr(dir / "a.exr", Image(64, 64));
  MemoryLimitScope limit(32 << 10);
  EXPECT_HAS(ErrorOf([&] { ReadImage(dir / "a.exr"); }), "the 64x64 image needs");
}

// ---------------------------------------------------------------- renders

TEST(RenderMemory, AFilmBeyondMemoryIsRefused) {
  SceneDesc scene;
  scene.camera.width = scene.camera.height = 200000;
  MemoryLimitScope limit(uint64_t(24) << 30);
  EXPECT_EQ(ErrorOf([&] { CheckRenderFits(scene, RenderSettings()); }), "the image needs 1.86 TB; this machine has 24 GB");
  // A crop of it fits, but an image of more than 2^32 pixels cannot have 32-bit pixel keys.
  RenderSettings crop;
  crop.cropX1 = crop.cropY1 = 16;
  EXPECT_HAS(ErrorOf([&] { CheckRenderFits(scene, crop); }), "at most 4294967296 are supported (32-bit pixel keys)");
  scene.camera.width = scene.camera.height = 1000;
  CheckRenderFits(scene, RenderSettings());
  // Queues too: a stream of 2^28 paths on one thread.
  RenderSettings wide;
  wide.wavefrontSize = wide.streamSize = size_t(1) << 28;
  scene.sampler.sampleCount = 512;
  EXPECT_HAS(ErrorOf([&] { CheckRenderFits(scene, wide); }), "the ray queue memory (--stream, --wavefront) needs");
}

TEST(RenderMemory, FormatBytes) {
  EXPECT_EQ(FormatBytes(900), "900 bytes");
  EXPECT_EQ(FormatBytes(1536), "1.5 KB");
  EXPECT_EQ(FormatBytes(uint64_t(596) << 30), "596 GB");
  EXPECT_EQ(FormatBytes(uint64_t(23) << 30 | uint64_t(512) << 20), "23.5 GB");
}

// ---------------------------------------------------------------- scenes that show nothing

SceneDesc Loaded(const std::string& body, const std::string& integrator) {
  TempDir dir;
  dir.Write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const std::string xml = "<scene><integrator type=\"" + integrator + "\"/><camera type=\"perspective\"/>" + body +
                          "</scene>";
  return *ParseSceneString(xml, "s.xml", dir / "").scene;
}

TEST(SceneWarnings, NothingToHitOrNoLightTheIntegratorSees) {
  const std::string quad = "<mesh type=\"obj\"><string name=\"filename\" value=\"quad.obj\"/></mesh>";
  const std::string lamp = "<mesh type=\"obj\"><string name=\"filename\" value=\"quad.obj\"/><emitter type=\"area\">"
                           "<color name=\"radiance\" value=\"1,1,1\"/></emitter></mesh>";
  const std::string point = "<emitter type=\"point\"><point name=\"position\" value=\"0,0,1\"/>"
                            "<color name=\"power\" value=\"1,1,1\"/></emitter>";
  const std::string dark = "<emitter type=\"point\"><point name=\"position\" value=\"0,0,1\"/>"
                           "<color name=\"power\" value=\"0,0,0\"/></emitter>";
  auto warnings = [](const SceneDesc& s) { return SceneWarnings(s); };
  EXPECT_TRUE(warnings(Loaded(lamp, "path_mis")).empty());
  EXPECT_TRUE(warnings(Loaded(quad, "normals")).empty());  // needs no light
  EXPECT_TRUE(warnings(Loaded(quad + point, "path_ems")).empty());
  ASSERT_EQ(warnings(Loaded("", "ao")).size(), 1u);
  EXPECT_EQ(warnings(Loaded("", "ao"))[0], "s.xml: the scene has no mesh: every camera ray misses, so ao renders black");
  EXPECT_EQ(warnings(Loaded(quad, "path_mis")).at(0),
            "s.xml: the scene has no emitter: path_mis lights the image by emitters only, so it renders black");
  EXPECT_HAS(warnings(Loaded(quad + dark, "direct_ems")).at(0), "every emitter has zero radiance or power");
  EXPECT_HAS(warnings(Loaded(quad + point, "path_mats")).at(0), "only point lights, which path_mats cannot hit");
  EXPECT_EQ(warnings(Loaded("", "path_mis")).size(), 2u);  // both
}

}  // namespace
}  // namespace wf
