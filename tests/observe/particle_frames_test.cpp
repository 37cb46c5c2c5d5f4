// Frames for ParaView and OVITO, read back by readers that share no code with the writer: a tiny
// parser of the LAMMPS dump here, and VTK's own XML reader (Debian's python3-vtk9) for the .vtp and
// .pvd files. The frame at the end of the last cycle must be the run's final state, bit for bit
// (result.json carries it for small beds).

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/small_scenes.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

struct DumpFrame {
  long step = 0;
  std::vector<int> id;
  std::vector<double> r, x, y, vx, vy, w;
};

std::vector<DumpFrame> read_dump(const std::filesystem::path& file) {
  std::vector<DumpFrame> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line != "ITEM: TIMESTEP") continue;
    DumpFrame f;
    std::getline(in, line);
    f.step = std::stol(line);
    std::getline(in, line);  // ITEM: NUMBER OF ATOMS
    std::getline(in, line);
    const int n = std::stoi(line);
    for (int k = 0; k < 4; ++k) std::getline(in, line);  // box
    std::getline(in, line);
    EXPECT_EQ(line, "ITEM: ATOMS id radius x y vx vy omegaz");
    for (int i = 0; i < n; ++i) {
      std::getline(in, line);
      std::istringstream s(line);
      int id;
      double r, x, y, vx, vy, w;
      s >> id >> r >> x >> y >> vx >> vy >> w;
      f.id.push_back(id), f.r.push_back(r), f.x.push_back(x), f.y.push_back(y), f.vx.push_back(vx), f.vy.push_back(vy), f.w.push_back(w);
    }
    out.push_back(f);
  }
  return out;
}

json frames_scene() {
  json s = test::small_shaken_bed(40, 8);  // small enough that result.json holds the final state
  s["observables"] = {"frames"};
  s["frames"] = {{"per_cycle", 4}, {"formats", {"vtp", "lammps"}}};
  s["run"] = {{"settle", {{"min_time", 0.02}, {"max_time", 0.1}}}, {"warmup_cycles", 1}, {"measure_cycles", 2}};
  return s;
}

TEST(ParticleFrames, TheLammpsDumpHoldsEveryFrameAndEndsAtTheFinalState) {
  test::TempDir dir;
  test::write_json(dir / "s.json", frames_scene());
  auto r = test::run_shaker("run '" + (dir / "s.json").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json rec = test::read_json(dir / "out" / "result.json");
  const auto frames = read_dump(dir / "out" / "frames" / "frames.lammpstrj");
  // 4 a cycle over 2 cycles, and the end of the last one.
  ASSERT_EQ(frames.size(), 9u);
  const long spc = rec["steps_per_cycle"].get<long>();
  EXPECT_EQ(frames[1].step, spc / 4);
  EXPECT_EQ(frames.back().step, 2 * spc);
  const json& fin = rec["final_state"];
  const DumpFrame& last = frames.back();
  ASSERT_EQ(last.id.size(), 40u);
  for (std::size_t i = 0; i < 40; ++i) {
    EXPECT_EQ(last.id[i], static_cast<int>(i));
    EXPECT_EQ(last.x[i], fin["x"][i].get<double>()) << i;  // %.17g: the same double
    EXPECT_EQ(last.y[i], fin["y"][i].get<double>()) << i;
    EXPECT_EQ(last.vx[i], fin["vx"][i].get<double>()) << i;
    EXPECT_EQ(last.vy[i], fin["vy"][i].get<double>()) << i;
    EXPECT_EQ(last.w[i], fin["omega"][i].get<double>()) << i;
    EXPECT_GE(last.r[i], 0.45e-3);
    EXPECT_LE(last.r[i], 0.55e-3);
  }
  EXPECT_EQ(rec["observables"]["frames"]["frames"], 9);
  EXPECT_EQ(rec["observables"]["frames"]["files"].size(), 3u);  // particles.pvd, container.pvd, the dump
  // Nothing left over from writing.
  for (const auto& e : std::filesystem::directory_iterator(dir / "out" / "frames"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(ParticleFrames, VtkReadsTheSeriesAndTheLastFrameIsTheFinalState) {
  if (test::run_command("/usr/bin/python3 -c 'import vtkmodules.vtkIOXML' >/dev/null").exit_code != 0)
    GTEST_SKIP() << "VTK's Python reader is not installed (apt-get install python3-vtk9; scripts/setup.sh does it)";
  test::TempDir dir;
  test::write_json(dir / "s.json", frames_scene());
  auto r = test::run_shaker("run '" + (dir / "s.json").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // VTK reads the .pvd's last dataset and prints what it found, one JSON object.
  std::ofstream(dir / "read.py") << R"(import json, sys, xml.etree.ElementTree as ET
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
d = sys.argv[1]
def read(f):
    r = vtkXMLPolyDataReader(); r.SetFileName(d + '/' + f); r.Update(); return r.GetOutput()
files = [e.get('file') for e in ET.parse(d + '/particles.pvd').getroot().iter('DataSet')]
p = read(files[-1])
arr = lambda n: [p.GetPointData().GetArray(n).GetTuple(i) for i in range(p.GetNumberOfPoints())]
c = read([e.get('file') for e in ET.parse(d + '/container.pvd').getroot().iter('DataSet')][-1])
print(json.dumps({'frames': len(files), 'n': p.GetNumberOfPoints(), 'verts': p.GetNumberOfVerts(),
                  'xy': [p.GetPoint(i)[:2] for i in range(p.GetNumberOfPoints())],
                  'id': [t[0] for t in arr('id')], 'velocity': arr('velocity'), 'spin': [t[0] for t in arr('spin')],
                  'contacts': [t[0] for t in arr('contacts')], 'walls': [t[0] for t in arr('walls_touched')],
                  'container_lines': c.GetNumberOfLines(), 'container': [c.GetPoint(i)[:2] for i in range(c.GetNumberOfPoints())]}))
)";
  auto py = test::run_command("/usr/bin/python3 '" + (dir / "read.py").string() + "' '" + (dir / "out" / "frames").string() + "'");
  ASSERT_EQ(py.exit_code, 0) << py.output;
  const json v = json::parse(py.output);
  const json fin = test::read_json(dir / "out" / "result.json")["final_state"];
  EXPECT_EQ(v["frames"], 9);
  ASSERT_EQ(v["n"], 40);
  EXPECT_EQ(v["verts"], 40);
  int on_floor = 0;
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(v["id"][i].get<double>(), i);
    EXPECT_EQ(v["xy"][i][0].get<double>(), fin["x"][i].get<double>()) << i;
    EXPECT_EQ(v["xy"][i][1].get<double>(), fin["y"][i].get<double>()) << i;
    EXPECT_EQ(v["velocity"][i][0].get<double>(), fin["vx"][i].get<double>()) << i;
    EXPECT_EQ(v["velocity"][i][1].get<double>(), fin["vy"][i].get<double>()) << i;
    EXPECT_EQ(v["spin"][i].get<double>(), fin["omega"][i].get<double>()) << i;
    EXPECT_GE(v["contacts"][i].get<double>(), 0);
    on_floor += static_cast<int>(v["walls"][i].get<double>()) & 1;
  }
  // A settled bed of 40 discs on a floor 8 d wide, at the end of a cycle (phase 0, the bed resting
  // on the floor): most of the bottom row touches the floor.
  EXPECT_GE(on_floor, 4);
  EXPECT_EQ(v["container_lines"], 3);  // floor and two walls
  EXPECT_EQ(v["container"].size(), 4u);
}

TEST(ParticleFrames, ASceneWithoutFramesWritesNoneAndAFramesBlockNeedsTheObservable) {
  test::TempDir dir;
  json s = frames_scene();
  s["observables"] = json::array();
  test::write_json(dir / "s.json", s);
  auto r = test::run_shaker("validate '" + (dir / "s.json").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/frames: sets up frames, but /observables does not request \"frames\""), std::string::npos) << r.output;
  s.erase("frames");
  test::write_json(dir / "s.json", s);
  r = test::run_shaker("run '" + (dir / "s.json").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "frames"));
  s = frames_scene();
  s["frames"]["formats"] = {"vtk"};
  test::write_json(dir / "s.json", s);
  r = test::run_shaker("validate '" + (dir / "s.json").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/frames/formats/0: unknown format \"vtk\" (allowed: vtp, lammps)"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shaker
