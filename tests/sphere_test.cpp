// Analytic spheres (<mesh type="sphere">): loading, the ray-sphere quadratic and its robustness
// for rays leaving a sphere, the SIMD stages against their one-lane maths, sphere-light
// sampling's chi-square test against the pdf the MIS weights use, analytic t-tests of an
// emitting sphere, plans, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "tools/analysis/chi2_test.h"
#include "core/error.h"
#include "core/frame.h"
#include "core/rng.h"
#include "tools/analysis/t_test.h"
#include "core/warp.h"
#include "kernels/intersect.h"
#include "kernels/sample_lights.h"
#include "kernels/plan.h"
#include "kernels/ray_offset.h"
#include "kernels/renderer.h"
#include "tools/analysis/sample_statistics.h"
#include "kernels/scene_tables.h"
#include "kernels/sphere_lanes.h"
#include "kernels/sphere_quadratic.h"
#include "scene/scene_features.h"
#include "scene/scene_hash.h"
#include "scene/scene_loader.h"
#include "scene/sphere_mesh.h"
#include "tests/render_determinism.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

SceneDesc SphereScene(Vec3 c, float r, bool emitter) {
  SceneDesc s;
  s.file = "spheres";
  s.bsdfs.push_back(BsdfDesc{});
  MeshDesc m;
  MakeSphereMesh(c, r, m);
  m.bsdf = 0;
  if (emitter) {
    EmitterDesc e;
    e.radiance = Color3(1.0f);
    e.mesh = 0;
    m.emitter = 0;
    s.emitters.push_back(e);
  }
  s.meshes.push_back(m);
  return s;
}

std::string ErrorOf(const std::string& xml) {
  try {
    ParseSceneString(xml, "s.xml", ".");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SphereLoading, DefaultsAndChecks) {
  const SceneFile f = ParseSceneString(
      "<scene><integrator type=\"normals\"/><camera type=\"perspective\"/><mesh type=\"sphere\"/>"
      "<mesh type=\"sphere\"><point name=\"center\" value=\"1,2,3\"/><float name=\"radius\" value=\"0.5\"/>"
      "<emitter type=\"area\"><color name=\"radiance\" value=\"1,1,1\"/></emitter></mesh></scene>",
      "s.xml", ".");
  const SceneDesc& s = *f.scene;
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_TRUE(s.meshes[0].sphere);
  EXPECT_EQ(s.meshes[0].center, Vec3(0, 0, 0));
  EXPECT_EQ(s.meshes[0].radius, 1.0f);
  EXPECT_EQ(s.meshes[1].center, Vec3(1, 2, 3));
  EXPECT_FLOAT_EQ(s.meshes[1].surfaceArea, 4 * kPi * 0.25f);
  EXPECT_EQ(s.meshes[1].emitter, 0);
  const SceneFeatures ft = ComputeSceneFeatures(s);
  EXPECT_EQ(ft.sphereCount, 2u);
  EXPECT_TRUE(ft.hasSphereEmitters);
  EXPECT_NE(ErrorOf("<scene><mesh type=\"sphere\"><float name=\"radius\" value=\"0\"/></mesh></scene>")
                .find("radius"), std::string::npos);
  EXPECT_NE(ErrorOf("<scene><mesh type=\"sphere\"><string name=\"filename\" value=\"a.obj\"/></mesh></scene>")
                .find("filename"), std::string::npos);
}

// A render's identity hashes the XML and the mesh files; a sphere has no file.
TEST(SphereLoading, SceneContentHashSkipsTheSpheresFile) {
  const SceneDesc s = LoadScene(test::DataDir() + "/scenes/cbox/cbox-analytic-spheres.xml");
  EXPECT_EQ(SceneContentHash(s).size(), SceneContentHash(LoadScene(test::DataDir() + "/scenes/cbox/cbox.xml")).size());
}

TEST(SphereQuadratic, NearAndFarRootsMissesAndTangents) {
  float t = 0;
  ASSERT_TRUE(SphereNearestHit({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1, 0, kInf, &t));
  EXPECT_FLOAT_EQ(t, 4);
  ASSERT_TRUE(SphereNearestHit({0, 0, -5}, {0, 0, 2}, {0, 0, 0}, 1, 0, kInf, &t));  // d need not be unit
  EXPECT_FLOAT_EQ(t, 2);
  ASSERT_TRUE(SphereNearestHit({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, 2, 0, kInf, &t));  // from inside
  EXPECT_FLOAT_EQ(t, 2);
  EXPECT_FALSE(SphereNearestHit({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1, 0, 3.9f, &t));  // beyond tfar
  EXPECT_FALSE(SphereNearestHit({0, 0, -5}, {0, 0, -1}, {0, 0, 0}, 1, 0, kInf, &t));  // behind
  EXPECT_FALSE(SphereNearestHit({0, 1.001f, -5}, {0, 0, 1}, {0, 0, 0}, 1, 0, kInf, &t));
  // Far from the origin, a small sphere: the roots keep their relative accuracy.
  ASSERT_TRUE(SphereNearestHit({1000, 1000, 990}, {0, 0, 1}, {1000, 1000, 1000}, 0.01f, 0, kInf, &t));
  EXPECT_NEAR(t, 9.99f, 1e-3f);
}

// Rays leaving a sphere's surface at the resolved point, offset by its error bound: outwards
// they never meet the sphere again; inwards they meet its far side, not the point they left.
// Spheres far from the origin and of very different sizes, through Embree's user geometry.
TEST(SphereRobustness, RaysLeavingTheSurfaceDoNotRehitIt) {
  SequenceRng rng(11);
  int outwardRehits = 0, inwardShort = 0, tested = 0;
  for (int k = 0; k < 40; ++k) {
    const float r = std::pow(10.0f, -2.0f + 4.0f * rng.Next());
    const Vec3 c{(rng.Next() - 0.5f) * 2000, (rng.Next() - 0.5f) * 2000, (rng.Next() - 0.5f) * 2000};
    const SceneDesc scene = SphereScene(c, r, false);
    const RayTracer tracer(scene);
    for (int i = 0; i < 500; ++i) {
      // A ray from outside at a random point of the sphere.
      const Vec3 w = SquareToUniformSphere({rng.Next(), rng.Next()});
      const Vec3 o = c + w * (r * (1.5f + 10 * rng.Next()));
      const Vec3 target = c + SquareToUniformSphere({rng.Next(), rng.Next()}) * (0.9f * r);
      const Vec3 d = Normalize(target - o);
      RayTracer::Hit h;
      if (!tracer.IntersectOne(o, d, 0, kInf, &h)) continue;
      const SphereSurface s = SphereSurfaceOne(c, r, o + d * h.t);
      const Frame f = Frame::FromNormal(s.n);
      Vec3 out = SquareToUniformHemisphere({rng.Next(), rng.Next()});
      out.z = std::max(out.z, 1e-3f);  // not exactly tangent
      const Vec3 dOut = Normalize(f.ToWorld(out)), dIn = -dOut;
      ++tested;
      RayTracer::Hit again;
      if (tracer.IntersectOne(OffsetRayOrigin(s.p, s.n, s.err, dOut), dOut, 0, kInf, &again)) ++outwardRehits;
      // Inwards: the chord through the sphere is 2 r cos(theta).
      const bool in = tracer.IntersectOne(OffsetRayOrigin(s.p, s.n, s.err, dIn), dIn, 0, kInf, &again);
      if (!in || again.t < 0.5f * 2 * r * Dot(dOut, s.n)) ++inwardShort;
    }
  }
  EXPECT_GT(tested, 15000);
  EXPECT_EQ(outwardRehits, 0);
  EXPECT_EQ(inwardShort, 0);
}

// resolve-sphere-hits on SIMD lanes equals its one-lane maths bit for bit, for lanes of several
// spheres mixed with misses and triangle hits (which it leaves alone).
TEST(SphereLanes, ResolveEqualsOneLaneBitForBit) {
  SceneDesc scene = SphereScene({1, 2, 3}, 0.7f, false);
  MeshDesc second;
  MakeSphereMesh({-40, 5, 300}, 12.0f, second);
  second.bsdf = 0;
  scene.meshes.push_back(second);
  const SceneTables t = MakeSceneTables(scene);
  const RayTracer tracer(scene);
  const size_t n = 1000;
  RayQueue q;
  q.Reserve(n + 64);
  SequenceRng rng(5);
  for (size_t i = 0; i < n; ++i) {
    const size_t g = i % 3;  // 2: aimed at nothing
    const Vec3 c = g == 0 ? Vec3(1, 2, 3) : Vec3(-40, 5, 300);
    const float r = g == 0 ? 0.7f : 12.0f;
    const Vec3 o = c + SquareToUniformSphere({rng.Next(), rng.Next()}) * (3 * r);
    Vec3 d = Normalize(c + SquareToUniformSphere({rng.Next(), rng.Next()}) * (0.8f * r) - o);
    if (g == 2) d = -d;
    RayTracer::Hit h;
    const bool hit = tracer.IntersectOne(o, d, 0, kInf, &h);
    q.orgX[i] = o.x, q.orgY[i] = o.y, q.orgZ[i] = o.z;
    q.dirX[i] = d.x, q.dirY[i] = d.y, q.dirZ[i] = d.z;
    q.tfar[i] = hit ? h.t : kInf;
    q.geomId[i] = hit ? h.geomId : RayTracer::kInvalidId;
    q.u[i] = q.v[i] = q.ngX[i] = q.ngY[i] = q.ngZ[i] = q.nsX[i] = q.nsY[i] = q.nsZ[i] = q.pError[i] = -7.0f;
  }
  q.size = n;
  RayQueue before;
  before.Reserve(n + 64);
  for (size_t i = 0; i < n; ++i) {
    before.orgX[i] = q.orgX[i], before.orgY[i] = q.orgY[i], before.orgZ[i] = q.orgZ[i];
    before.dirX[i] = q.dirX[i], before.dirY[i] = q.dirY[i], before.dirZ[i] = q.dirZ[i];
    before.tfar[i] = q.tfar[i];
  }
  ResolveSphereLanes(t.spheres, 0, n, &q);
  size_t hits = 0;
  for (size_t i = 0; i < n; ++i) {
    if (q.geomId[i] == RayTracer::kInvalidId) {
      EXPECT_EQ(q.orgX[i], before.orgX[i]);
      EXPECT_EQ(q.pError[i], -7.0f);
      continue;
    }
    ++hits;
    const uint32_t g = q.geomId[i];
    const Vec3 o{before.orgX[i], before.orgY[i], before.orgZ[i]}, d{before.dirX[i], before.dirY[i], before.dirZ[i]};
    const SphereSurface s = SphereSurfaceOne({t.spheres.cx[g], t.spheres.cy[g], t.spheres.cz[g]}, t.spheres.radius[g],
                                             o + d * before.tfar[i]);
    const float lanes[] = {q.orgX[i], q.orgY[i], q.orgZ[i], q.ngX[i], q.ngY[i], q.ngZ[i],
                           q.nsX[i],  q.nsY[i],  q.nsZ[i],  q.u[i],   q.v[i],   q.pError[i]};
    const float one[] = {s.p.x, s.p.y, s.p.z, s.n.x, s.n.y, s.n.z, s.n.x, s.n.y, s.n.z, s.u, s.v, s.err};
    ASSERT_EQ(std::memcmp(lanes, one, sizeof(one)), 0) << "entry " << i;
  }
  EXPECT_GT(hits, n / 2);
}

TEST(SphereLanes, UvAndNormalAsTheEthEditionDefines) {
  for (Vec3 n : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1),
                 Normalize(Vec3(0.3f, -0.5f, 0.8f)), Normalize(Vec3(-0.7f, -0.1f, -0.2f))}) {
    const SphereSurface s = SphereSurfaceOne({2, 3, 4}, 2.0f, Vec3(2, 3, 4) + n * 2.0f);
    EXPECT_NEAR(s.u, 0.5f + std::atan2(n.y, n.x) / (2 * kPi), 2e-6f) << n.x << " " << n.y << " " << n.z;
    EXPECT_NEAR(s.v, 0.5f + std::asin(n.z) / kPi, 2e-6f);
    EXPECT_NEAR(Length(s.n - n), 0.0f, 1e-6f);
  }
}

// The fraction of a sphere's area (centre at distance D along +z, radius r) that a point at
// the origin sees at directions within angle theta of +z on the sphere's near side: with t the
// near root along that direction and alpha the hit's angle from the sphere's axis towards the
// viewer, the cap's area fraction (1 - cos alpha) / 2. At the silhouette it is (1 - r / D) / 2.
double VisibleAreaFraction(double cosTheta, double D, double r) {
  const double sin2 = std::max(0.0, 1 - cosTheta * cosTheta);
  const double t = D * cosTheta - std::sqrt(std::max(0.0, r * r - D * D * sin2));
  const double cosAlpha = (D - t * cosTheta) / r;
  return (1 - cosAlpha) / 2;
}

// Sphere-light sampling through the SIMD kernel (its shadow rays' directions) from points
// outside the sphere. The pdf the MIS weights use (pick d^2 / (A cos) where the direction meets
// the sphere) has an integrable singularity at the silhouette that a quadrature cannot take
// cell by cell, so the expected counts come from its exact integral over each cell (the visible
// area fraction above), and the test checks that this integral is the MIS pdf's on the rows
// away from the silhouette, and that each sample's own pdf is the MIS pdf of its direction.
// Only front-facing samples count: the masses sum to (1 - r / D) / 2.
TEST(SphereLightSampling, ChiSquareAgainstTheMisPdf) {
  struct Case {
    Vec3 x, c;
    float r;
  };
  const Case cases[] = {{{0, 0, 0}, {0, 0, 1.5f}, 1.0f},
                        {{0.2f, -0.1f, 0.3f}, {3.2f, 1.9f, 1.3f}, 1.0f},
                        {{100, 100, 100}, {100, 100, 110}, 0.5f}};
  for (const Case& k : cases) {
    const SceneDesc scene = SphereScene(k.c, k.r, true);
    const SceneTables t = MakeSceneTables(scene);
    const size_t n = kLightChunk;
    RayQueue q;
    q.Reserve(n);
    ShadowQueue s;
    s.Reserve(n);
    for (size_t i = 0; i < n; ++i) {
      q.orgX[i] = k.x.x, q.orgY[i] = k.x.y, q.orgZ[i] = k.x.z;
      q.ngX[i] = 0, q.ngY[i] = 0, q.ngZ[i] = 1;
      q.pError[i] = 0;  // no offset: the shadow rays start at x
      q.slot[i] = uint32_t(i);
    }
    q.size = n;
    LightLaneBuffers b;
    SequenceRng rng(7);
    auto sample = [&]() {
      for (size_t i = 0; i < n; ++i) {
        b.u1[i] = rng.Next(), b.u2[i] = rng.Next();
        b.emitter[i] = 0, b.record[i] = t.lights.first[0], b.flags[i] = kLightActive | kLightSphere;
      }
      SphereLightLanes(b, n, t.lights, t.emitterPickPdf, q, 0, &s);
    };
    const double D = Length(k.c - k.x), r = k.r;
    const Frame frame = Frame::FromNormal(Normalize(k.c - k.x));
    const float area = 4 * kPi * k.r * k.r;
    auto misPdf = [&](Vec3 w) {
      float tHit;
      if (!SphereNearestHit(k.x, w, k.c, k.r, 0, kInf, &tHit)) return 0.0f;
      const float cosL = -Dot(Normalize(k.x + w * tHit - k.c), w);
      return cosL > 0 ? t.emitterPickPdf * tHit * tHit / (area * cosL) : 0.0f;
    };
    // Rows of cos(theta) over [cos theta_max - margin, 1], columns of phi; one extra cell below.
    // The samples pile up at the silhouette (the pdf's singularity), where rounding moves some
    // a few floats outside: the first row reaches a little below it (there F is constant).
    const int rows = 16, cols = 16;
    const double cosMax = std::sqrt(1 - r * r / (D * D)), cosMin = cosMax - 1e-3 * (1 - cosMax);
    auto rowEdge = [&](int i) { return cosMin + (1 - cosMin) * double(i) / rows; };
    auto F = [&](double c) { return VisibleAreaFraction(std::max(c, cosMax), D, r); };
    const uint64_t count = 200000;
    std::vector<double> observed(size_t(rows * cols + 1), 0.0), expected(size_t(rows * cols + 1), 0.0);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        expected[size_t(i * cols + j)] = double(count) / cols * (F(rowEdge(i)) - F(rowEdge(i + 1)));
    uint64_t accepted = 0, grazing = 0;
    for (uint64_t drawn = 0; drawn < count; drawn += n) {
      sample();
      for (size_t i = 0; i < n && drawn + i < count; ++i) {
        if (!(s.tfar[i] >= 0)) continue;  // faces away: no sample
        ++accepted;
        const Vec3 w{s.dirX[i], s.dirY[i], s.dirZ[i]};
        const Vec3 l = frame.ToLocal(w);
        const int row = int(std::floor((double(l.z) - cosMin) / (1 - cosMin) * rows));
        const double phi = std::atan2(double(l.y), double(l.x)) + kPi;
        const int col = std::min(cols - 1, int(phi / (2 * kPi) * cols));
        observed[row < 0 ? size_t(rows * cols) : size_t(std::min(row, rows - 1) * cols + col)] += 1;
        const float p = misPdf(w);  // the sample's pdf is the MIS pdf of its direction
        // Away from the silhouette, where a rounding of the direction moves the pdf by more (or
        // makes it miss the sphere).
        const float silhouette = 5 * t.emitterPickPdf * float(D * D) / area;
        if (p > 0 && p < silhouette) {
          EXPECT_NEAR(s.lightPdf[i], p, 2e-3f * p) << i;
        }
        if (p == 0) {
          ++grazing;
          EXPECT_GT(s.lightPdf[i], silhouette) << i;
        }
      }
    }
    Chi2Options o;
    o.testCount = 3;
    const Chi2Result res = Chi2Evaluate(observed, expected, rows, cols, count, o);
    EXPECT_TRUE(res.pass) << "D / r = " << D / r << ": " << res.summary << res.reason;
    EXPECT_NEAR(double(accepted) / double(count), (1 - r / D) / 2, 4e-3) << "front-facing fraction";
    EXPECT_NEAR(VisibleAreaFraction(cosMax, D, r), (1 - r / D) / 2, 1e-6);
    EXPECT_LT(grazing, accepted / 200);
    // The exact masses are the MIS pdf's integral: rows clear of the silhouette, midpoint rule.
    for (int i = 2; i < rows; ++i) {
      const int steps = 400;
      double mass = 0;
      for (int m = 0; m < steps; ++m) {
        const double c = rowEdge(i) + (rowEdge(i + 1) - rowEdge(i)) * (m + 0.5) / steps;
        const Vec3 w = frame.ToWorld({float(std::sqrt(1 - c * c)), 0.0f, float(c)});
        mass += double(misPdf(w)) * 2 * kPi * (rowEdge(i + 1) - rowEdge(i)) / steps;
      }
      const double exact = F(rowEdge(i)) - F(rowEdge(i + 1));
      EXPECT_NEAR(mass, exact, 2e-3 * exact + 1e-7) << "row " << i;
    }
  }
}

// The sphere lights' shadow rays on SIMD lanes equal the one-lane point (SphereLightPointOne)
// taken through the same scalar operations bit for bit: pdf, Le / pdf, direction, extent.
TEST(SphereLightSampling, LanesEqualOneLaneBitForBit) {
  const Vec3 c{1.5f, -2, 40}, x{0.25f, 0.5f, 30};
  const float r = 3;
  SceneDesc scene = SphereScene(c, r, true);
  scene.emitters[0].radiance = Color3(0.5f, 2, 7);
  const SceneTables t = MakeSceneTables(scene);
  const size_t n = kLightChunk - 3;  // a partial last vector
  RayQueue q;
  q.Reserve(kLightChunk);
  ShadowQueue s;
  s.Reserve(kLightChunk);
  LightLaneBuffers b;
  SequenceRng rng(9);
  for (size_t i = 0; i < kLightChunk; ++i) {
    q.orgX[i] = x.x, q.orgY[i] = x.y, q.orgZ[i] = x.z;
    q.ngX[i] = 0, q.ngY[i] = 0, q.ngZ[i] = 1;
    q.pError[i] = 0;
    q.slot[i] = uint32_t(i);
    b.u1[i] = rng.Next(), b.u2[i] = rng.Next();
    b.emitter[i] = 0, b.record[i] = t.lights.first[0];
    b.flags[i] = i % 7 == 3 ? 0u : kLightActive | kLightSphere;  // some lanes sample nothing
    s.tfar[i] = -5;  // lanes that are not the sphere's keep what they hold
  }
  SphereLightLanes(b, n, t.lights, t.emitterPickPdf, q, 0, &s);
  size_t front = 0;
  for (size_t i = 0; i < kLightChunk; ++i) {
    if (i >= n || b.flags[i] == 0) {
      EXPECT_EQ(s.tfar[i], -5.0f) << i;
      continue;
    }
    Vec3 y, nl;
    SphereLightPointOne(c, r, b.u1[i], b.u2[i], &y, &nl);
    const Vec3 v = y - x;
    const float dist = std::sqrt(Dot(v, v));
    const float cosL = -Dot(nl, v) / dist;
    if (!(cosL > 0)) {
      EXPECT_EQ(s.tfar[i], -1.0f) << i;
      continue;
    }
    ++front;
    const float pdf = (t.emitterPickPdf * dist * dist) / (t.lights.area[0] * cosL);
    const float scale = 1 / pdf;
    const float invDist = 1 / dist;
    const float got[] = {s.lightPdf[i], s.contribR[i], s.contribG[i], s.contribB[i],
                         s.dirX[i],     s.dirY[i],     s.dirZ[i],     s.tfar[i]};
    const float want[] = {pdf, 0.5f * scale, 2 * scale, 7 * scale, v.x * invDist, v.y * invDist, v.z * invDist,
                          dist * (1.0f - 0x1p-12f)};
    ASSERT_EQ(std::memcmp(got, want, sizeof(got)), 0) << "lane " << i << ": pdf " << got[0] << " vs " << want[0];
  }
  EXPECT_GT(front, n / 4);
}

// data/tests/sphere-light.xml: a floor under an emitting sphere (derivation in the file).
TEST(SphereLightSampling, AnalyticTTests) {
  const SceneFile f = LoadSceneFile(test::DataDir() + "/tests/sphere-light.xml");
  ASSERT_TRUE(f.test.has_value());
  const TestDesc& t = *f.test;
  ASSERT_EQ(t.references.size(), t.scenes.size());
  const double alpha = SidakSignificance(t.significanceLevel, int(t.scenes.size()));
  for (size_t i = 0; i < t.scenes.size(); ++i) {
    const RunningStats st = SceneLuminanceStats(t.scenes[i], 200000, 1);
    const TTestResult r = StudentTTest(st, t.references[i], alpha);
    EXPECT_TRUE(r.pass) << "case " << i << " (" << t.scenes[i].integrator.type << "): " << r.summary;
  }
}

TEST(SpherePlans, SphereStagesOnlyInScenesWithSpheres) {
  const SceneDesc spheres = LoadScene(test::DataDir() + "/scenes/cbox/cbox-analytic-spheres.xml");
  const std::string p = DescribePlan(MakePlan(spheres.integrator, ComputeSceneFeatures(spheres)));
  EXPECT_NE(p.find("resolve-sphere-hits\n    resolve-hits"), std::string::npos) << p;
  EXPECT_NE(p.find("trace-closest +spheres"), std::string::npos) << p;
  EXPECT_NE(p.find("sample-lights +sphere-lights"), std::string::npos) << p;
  const SceneDesc cbox = LoadScene(test::DataDir() + "/scenes/cbox/cbox-spheres.xml");
  const std::string c = DescribePlan(MakePlan(cbox.integrator, ComputeSceneFeatures(cbox)));
  EXPECT_EQ(c.find("sphere"), std::string::npos) << c;
  // Spheres without emitters: sphere intersection, no sphere light sampling.
  SceneDesc dark = spheres;
  for (MeshDesc& m : dark.meshes)
    if (m.sphere && m.emitter >= 0) {
      const int gone = m.emitter;
      dark.emitters.erase(dark.emitters.begin() + gone);
      m.emitter = -1;
      for (MeshDesc& other : dark.meshes) other.emitter -= other.emitter > gone ? 1 : 0;
    }
  ASSERT_EQ(dark.emitters.size(), 1u);
  const std::string d = DescribePlan(MakePlan(dark.integrator, ComputeSceneFeatures(dark)));
  EXPECT_NE(d.find("resolve-sphere-hits"), std::string::npos) << d;
  EXPECT_EQ(d.find("sphere-lights"), std::string::npos) << d;
}

// Same image bit for bit whatever the threads, stream and wavefront sizes.
TEST(SphereRenders, BitwiseIdenticalForAnyThreadCountAndStreamSize) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox-analytic-spheres.xml");
  test::ExpectSameImageForAnyThreadsAndStreams(scene, 24, 24);
}

}  // namespace
}  // namespace wf
