// A third robot that exists only in this test: a 4-legged box written to a temporary folder (its
// MJCF, robot YAML with the square-wave controller, a damage and a map config), then `safe-ite map
// build` and `safe-ite adapt` end to end. Nothing in the C++ knows this robot.
#include "cli_fixture.hpp"

using namespace cli;

namespace {

std::string leg_xml(const std::string& n, double x, double y) {
  std::ostringstream s;
  s << "      <body name='" << n << "_thigh' pos='" << x << " " << y << " 0'>\n"
    << "        <joint name='" << n << "_hip' axis='0 1 0'/>\n"
    << "        <geom name='" << n
    << "_thigh' type='capsule' fromto='0 0 0 0 0 -0.1' size='0.015' mass='0.1'/>\n"
    << "        <body name='" << n << "_shin' pos='0 0 -0.1'>\n"
    << "          <joint name='" << n << "_knee' axis='0 1 0'/>\n"
    << "          <geom name='" << n
    << "_shin' type='capsule' fromto='0 0 0 0 0 -0.1' size='0.012' mass='0.05'/>\n"
    << "        </body>\n      </body>\n";
  return s.str();
}

void write_box_robot(const fs::path& dir) {
  const std::vector<std::tuple<std::string, double, double>> legs = {
      {"fl", 0.14, 0.1}, {"fr", 0.14, -0.1}, {"hl", -0.14, 0.1}, {"hr", -0.14, -0.1}};
  std::ostringstream xml, yaml;
  xml << "<mujoco model='box4'>\n  <compiler angle='radian' autolimits='true'/>\n"
      << "  <option timestep='0.005'/>\n  <default>\n"
      << "    <joint damping='0.2' armature='0.005' limited='true' range='-1 1'/>\n"
      << "    <geom contype='1' conaffinity='0' friction='1 0.005 0.0001'/>\n"
      << "    <position kp='10' ctrllimited='true' ctrlrange='-1 1' forcelimited='true' forcerange='-3 3'/>\n"
      << "  </default>\n  <worldbody>\n"
      << "    <geom name='ground' type='plane' size='5 5 0.1' contype='0' conaffinity='1'/>\n"
      << "    <body name='box' pos='0 0 0.22'>\n      <freejoint/>\n"
      << "      <geom name='box' type='box' size='0.16 0.1 0.03' mass='1'/>\n";
  for (const auto& [n, x, y] : legs) xml << leg_xml(n, x, y);
  xml << "    </body>\n  </worldbody>\n  <actuator>\n";
  for (const auto& l : legs) {
    for (const char* j : {"_hip", "_knee"}) {
      xml << "    <position name='" << std::get<0>(l) << j << "' joint='" << std::get<0>(l) << j << "'/>\n";
    }
  }
  xml << "  </actuator>\n</mujoco>\n";
  yaml << "name: box4\nmodel: box4.xml\nspeed_body: box\nforward_axis: [1, 0, 0]\nground_geoms: "
          "[ground]\njoints:\n";
  for (const auto& l : legs)
    yaml << "  - {name: " << std::get<0>(l) << "_hip}\n  - {name: " << std::get<0>(l) << "_knee}\n";
  yaml << "controller:\n  type: square_wave\n  frequency: 1.5\n  signals:\n";
  for (const auto& l : legs) {
    const std::string n = std::get<0>(l);
    yaml << "    - {name: " << n << "_swing, drive: {" << n << "_hip: 0.4}}\n"
         << "    - {name: " << n << "_lift, drive: {" << n << "_knee: -0.6}}\n";
  }
  yaml << "contact_groups:\n";
  for (const auto& l : legs) yaml << "  " << std::get<0>(l) << ": [" << std::get<0>(l) << "_shin]\n";
  yaml << "episode: {duration: 1.0, settle: 0.2, ramp: 0.2}\n"
       << "validity: {down_axis: [0, 0, -1], min_down_cos: 0.3, min_height: 0.03}\n"
       << "damages:\n  stuck_knee: stuck_knee.yaml\n";
  std::ofstream(dir / "box4.xml") << xml.str();
  std::ofstream(dir / "box4.yaml") << yaml.str();
  std::ofstream(dir / "stuck_knee.yaml") << "name: stuck_knee\ndescription: front left knee locked straight\n"
                                         << "changes:\n  - {type: lock_joint, joint: fl_knee, angle: 0.0}\n";
  std::ofstream(dir / "map_box4.yaml")
      << "robot: box4.yaml\nseed: 4\nevaluations: 120\ncheckpoint_every: 60\nthreads: 2\n"
      << "archive:\n  dimensions:\n"
      << "    - {name: fl, bins: 3, lower: 0, upper: 1}\n    - {name: fr, bins: 3, lower: 0, upper: 1}\n"
      << "    - {name: hl, bins: 3, lower: 0, upper: 1}\n    - {name: hr, bins: 3, lower: 0, upper: 1}\n"
      << "    - {name: safety, bins: 3, lower: 1.0, upper: 2.5}\n"
      << "  measures: [speed, safety, fl, hr]\n"
      << "map_elites: {initial_batch: 60, batch_size: 30}\n";
}

}  // namespace

TEST(ThirdRobot, MapBuildAndAdaptFromFilesWrittenByTheTest) {
  const fs::path dir = fs::temp_directory_path() / ("safeite_box4_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_box_robot(dir);
  const std::string map = (dir / "box4.h5").string();
  const auto built = run(
      kBin + " map build --config " + (dir / "map_box4.yaml").string() + " --out " + map + " --quiet --json",
      dir);
  ASSERT_EQ(built.code, 0) << built.err;
  const auto shown = run(kBin + " map show " + map + " --json", dir);
  ASSERT_EQ(shown.code, 0) << shown.err;
  const auto s = nlohmann::json::parse(shown.out);
  EXPECT_NE(s.dump().find("box4"), std::string::npos) << s.dump();
  const auto log = dir / "adapt.jsonl";
  const auto adapted =
      run(kBin + " adapt --map " + map + " --algo site --damage stuck_knee --trials 3 --seed 1" + " --log " +
              log.string() + " --json",
          dir);
  ASSERT_EQ(adapted.code, 0) << adapted.err;
  const auto j = nlohmann::json::parse(adapted.out);
  EXPECT_EQ(j["trials"], 3);
  const auto lines = read_lines(log);
  // header, 3 trials, summary, and the re-runs of the best safe trial's gait (sim mode's 5 + 1)
  ASSERT_EQ(lines.size(), 5u + (j["best_safe"].is_null() ? 0 : 6));
  EXPECT_EQ(lines[1]["trial"], 1);
  EXPECT_EQ(lines[1]["params"].size(), 24u) << lines[1].dump();  // 8 signals x 3 parameters
  fs::remove_all(dir);
}
