// a3-headless --obj: a mesh per frame, read back and checked against the trajectory's CSV; and
// anti-aliasing (--no-aa) as a user sees it.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "image.h"
#include "run_command.h"

namespace a3 {
namespace {

using test::runCommand;
using test::tmpPath;

std::string headless(const std::string& args) { return std::string(A3_HEADLESS) + " " + args; }

struct Obj {
  std::vector<Eigen::Vector3d> v, vn;
  std::vector<Eigen::Vector2d> vt;
  std::vector<std::array<int, 3>> faces;  // 1-based vertex indices
  bool facesCarryAll = true;              // every corner reads a/a/a
};

Obj readObj(const std::string& path) {
  Obj obj;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      s >> p.x() >> p.y() >> p.z();
      obj.v.push_back(p);
    } else if (tag == "vn") {
      Eigen::Vector3d n;
      s >> n.x() >> n.y() >> n.z();
      obj.vn.push_back(n);
    } else if (tag == "vt") {
      Eigen::Vector2d t;
      s >> t.x() >> t.y();
      obj.vt.push_back(t);
    } else if (tag == "f") {
      std::array<int, 3> f{};
      for (int k = 0; k < 3; ++k) {
        std::string corner;
        s >> corner;
        int a = 0, b = 0, c = 0;
        if (std::sscanf(corner.c_str(), "%d/%d/%d", &a, &b, &c) != 3 || a != b || b != c)
          obj.facesCarryAll = false;
        f[k] = a;
      }
      obj.faces.push_back(f);
    }
  }
  return obj;
}

TEST(ObjExport, MeshesMatchTheCsvPositionsAtTheFramesTimes) {
  // 0.5 s at h = 0.01 and 10 frames per second: mesh k is the state of step 10 k.
  const std::string dir = tmpPath("obj-series"), csv = tmpPath("obj-series.csv");
  std::filesystem::remove_all(dir);
  const test::Result r =
      runCommand(headless("r 0.01 --until 0.5 --fps 10 --obj " + dir + " --csv " + csv));
  ASSERT_EQ(r.status, 0) << r.out;
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.insert(e.path().filename().string());
  ASSERT_EQ(names.size(), 6u);  // t = 0, 0.1, ..., 0.5
  EXPECT_TRUE(names.count("mesh_00000.obj") && names.count("mesh_00005.obj"));

  // CSV rows: step,t,particle,x,y,z,...
  std::map<long, std::map<int, Eigen::Vector3d>> rows;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    long step = 0;
    double t = 0;
    int particle = 0;
    Eigen::Vector3d x;
    s >> step >> t >> particle >> x.x() >> x.y() >> x.z();
    rows[step][particle] = x;
  }
  for (int k : {3, 5}) {
    char name[32];
    std::snprintf(name, sizeof name, "/mesh_%05d.obj", k);
    const Obj obj = readObj(dir + name);
    const auto& at = rows[10L * k];
    ASSERT_EQ(obj.v.size(), 225u);  // the default 15 × 15 cloth
    ASSERT_EQ(at.size(), obj.v.size()) << "no CSV rows at step " << 10 * k;
    for (std::size_t i = 0; i < obj.v.size(); ++i)
      EXPECT_LT((obj.v[i] - at.at(int(i))).norm(), 1e-7) << "mesh " << k << " vertex " << i;
    // Normals and (u, v) per vertex, 2 (n - 1)^2 triangles, each corner with all three.
    EXPECT_EQ(obj.vn.size(), obj.v.size());
    EXPECT_EQ(obj.vt.size(), obj.v.size());
    EXPECT_EQ(obj.faces.size(), 2u * 14 * 14);
    EXPECT_TRUE(obj.facesCarryAll);
    for (const auto& n : obj.vn) EXPECT_NEAR(n.norm(), 1.0, 1e-5);
    for (const auto& t : obj.vt) {
      EXPECT_GE(t.minCoeff(), 0.0);
      EXPECT_LE(t.maxCoeff(), 1.0);
    }
    for (const auto& f : obj.faces)
      for (int a : f) EXPECT_TRUE(a >= 1 && a <= int(obj.v.size()));
  }
}

TEST(ObjExport, RefusesAFolderWithOlderMeshesUnlessOverwrite) {
  const std::string dir = tmpPath("obj-again");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(runCommand(headless("r --until 0.1 --obj " + dir)).status, 0);
  test::Result r = runCommand(headless("r --until 0.1 --obj " + dir));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--overwrite"), std::string::npos) << r.out;
  EXPECT_EQ(runCommand(headless("r --until 0.1 --obj " + dir + " --overwrite")).status, 0);
}

/// Pixels whose colour is none of the few that a non-anti-aliased edge has on either side.
long blendedPixels(const render::Image& img) {
  std::set<std::uint32_t> colours;
  for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4)
    colours.insert(img.rgba[p] << 16 | img.rgba[p + 1] << 8 | img.rgba[p + 2]);
  return long(colours.size());
}

TEST(AntiAliasing, SoftensEdgesAndNoAaTurnsItOff) {
  const std::string aa = tmpPath("aa-on.png"), plain = tmpPath("aa-off.png");
  ASSERT_EQ(runCommand(headless("r --steps 100 --wireframe --size 200x150 --png " + aa)).status, 0);
  ASSERT_EQ(runCommand(headless("r --steps 100 --wireframe --size 200x150 --no-aa --png " + plain))
                .status,
            0);
  const render::Image a = render::readPng(aa), b = render::readPng(plain);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  // Averaged edges bring in-between colours: many more distinct colours than one pass.
  EXPECT_GT(blendedPixels(a), 2 * blendedPixels(b));
}

}  // namespace
}  // namespace a3
