// bench_sim [robot.yaml] [evaluations]: speed figures of the simulation, measured in one run.
//   1. `mujoco-testspeed <model> 20000 1` (if installed), MuJoCo's own steps/s for the model;
//   2. a bare mj_step loop on the same model (posture held), steps/s;
//   3. BatchEvaluator on 1 and 2 threads over the same random controllers: evaluations/s, physics
//      steps/s, and the share of evaluation wall time spent inside mj_step.
// Prints a table; targets: >= 85% inside mj_step, >= 1.8x with 2 threads, 1-thread evaluation
// steps/s >= 0.95 x testspeed's.

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "safeite/core/child_process.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/sim/controller.hpp"
#include "safeite/sim/robot_model.hpp"
#include "safeite/sim/threaded_evaluator.hpp"

namespace {

using namespace safeite;
using Clock = std::chrono::steady_clock;

double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double process_cpu_seconds() { return cpu_seconds(RUSAGE_SELF); }

// mujoco-testspeed's own steps/s (wall clock, as it prints it) and 20000 / its CPU time.
struct Testspeed {
  double steps_per_s = -1, steps_per_cpu_s = -1;
};

// Not installed (or failing): no figures (-1). Its stderr is captured and not shown.
Testspeed run_testspeed(const std::string& model) {
  Testspeed t;
  const double cpu0 = cpu_seconds(RUSAGE_CHILDREN);
  const ProcessOutput run = run_process({"mujoco-testspeed", model, "20000", "1"});
  std::istringstream out(run.out);
  for (std::string line; std::getline(out, line);) {
    const auto pos = line.find("Steps per second");
    if (pos != std::string::npos) t.steps_per_s = std::atof(line.substr(line.find(':', pos) + 1).c_str());
  }
  if (t.steps_per_s > 0) t.steps_per_cpu_s = 20000 / (cpu_seconds(RUSAGE_CHILDREN) - cpu0);
  return t;
}

struct Bare {
  double steps_per_s, steps_per_cpu_s;
};

Bare bare_step_loop(const sim::RobotModel& robot, int steps) {
  const mjModel& m = *robot.model();
  sim::DataPtr d = sim::make_data(m);
  mj_resetDataKeyframe(&m, d.get(), std::max(robot.keyframe_id(), 0));
  for (const auto& j : robot.config().joints) d->ctrl[j.actuator_id] = j.posture;
  const double cpu0 = process_cpu_seconds();
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) mj_step(&m, d.get());
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return {steps / wall, steps / (process_cpu_seconds() - cpu0)};
}

// The same episodes as the evaluator's (reset, settle holding the posture, then the controller),
// reduced to controller + mj_step: no validity checks, contact forces, descriptor or timers. Our
// evaluation loop's steps/s over this one's is the cost of everything the evaluator adds per step.
Bare plain_episodes(const sim::RobotModel& robot, const std::vector<std::vector<double>>& xs) {
  const mjModel& m = *robot.model();
  sim::DataPtr d = sim::make_data(m);
  const double dt = m.opt.timestep;
  const auto n_settle = std::llround(robot.config().episode.settle / dt);
  const auto n_steps = std::llround(robot.config().episode.duration / dt);
  double steps = 0;
  const double cpu0 = process_cpu_seconds();
  const auto t0 = Clock::now();
  for (const auto& x : xs) {
    const sim::PeriodicController controller(robot.config(), x);
    mj_resetDataKeyframe(&m, d.get(), std::max(robot.keyframe_id(), 0));
    if (robot.keyframe_id() < 0) mj_resetData(&m, d.get());
    for (const auto& j : robot.config().joints) d->ctrl[j.actuator_id] = j.posture;
    mj_forward(&m, d.get());
    for (long long k = 0; k < n_settle; ++k) mj_step(&m, d.get());
    for (long long k = 0; k < n_steps; ++k) {
      controller.targets(static_cast<double>(k) * dt, d->ctrl);
      mj_step(&m, d.get());
    }
    steps += static_cast<double>(n_settle + n_steps);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return {steps / wall, steps / (process_cpu_seconds() - cpu0)};
}

struct BatchFigures {
  double evals_per_s, steps_per_s, physics_share, valid_share;
  double evals_per_cpu_s;  // per CPU-second of this process: robust to other load on the machine
  double steps_per_cpu_s;
};

BatchFigures run_batch(const sim::RobotModel& robot, const std::vector<std::vector<double>>& xs,
                       int threads) {
  sim::ThreadedEvaluator batch(robot, sim::Damage(), threads);
  // warm-up: every worker evaluates once (and so settles once, see below)
  batch.evaluate(
      std::vector<std::vector<double>>(xs.begin(), xs.begin() + std::min<std::size_t>(xs.size(), threads)));
  const double cpu0 = process_cpu_seconds();
  const auto t0 = Clock::now();
  const auto rs = batch.evaluate(xs);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double cpu = process_cpu_seconds() - cpu0;
  // Physics steps actually simulated: an evaluation reports its settling steps too, but each worker
  // simulates settling only once, in the warm-up (later episodes copy the settled state, evaluator.hpp).
  const double settle_steps = std::round(robot.config().episode.settle / robot.model()->opt.timestep);
  double steps = -static_cast<double>(xs.size()) * settle_steps;
  double physics = 0, eval_wall = 0, valid = 0;
  for (const auto& r : rs) {
    steps += static_cast<double>(r.steps);
    physics += r.physics_time;
    eval_wall += r.wall_time;
    valid += r.valid ? 1 : 0;
  }
  return {xs.size() / wall,  steps / wall,    physics / eval_wall,
          valid / xs.size(), xs.size() / cpu, steps / cpu};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string path = argc > 1 ? argv[1] : sim::default_robot_path();
    const int n = argc > 2 ? std::atoi(argv[2]) : 200;
    const sim::RobotModel robot = sim::RobotModel::load(path);
    std::vector<std::vector<double>> xs;
    const Rng base(1);
    for (int i = 0; i < n; ++i) {
      Rng rng = base.split(static_cast<std::uint64_t>(i));
      std::vector<double> x(robot.num_params());
      for (double& v : x) v = rng.uniform();
      xs.push_back(x);
    }
    std::printf("robot %s (%s), %d random controllers, episode %.1f s + %.1f s settling, dt %.4f s\n",
                robot.name().c_str(), robot.config().model_file.c_str(), n, robot.config().episode.duration,
                robot.config().episode.settle, robot.model()->opt.timestep);
    double load[3] = {0, 0, 0};
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
      if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
      std::fclose(f);
    }
    std::printf("load average before the run: %.2f (1 min), %u hardware threads\n", load[0],
                std::thread::hardware_concurrency());
    const Testspeed ts = run_testspeed(robot.config().model_file);
    const Bare bare = bare_step_loop(robot, 20000);
    const BatchFigures one = run_batch(robot, xs, 1);
    const Bare plain = plain_episodes(robot, xs);
    const BatchFigures two = run_batch(robot, xs, 2);
    // Wall-clock figures need an idle machine; per-CPU-second figures do not (each thread's work
    // is measured by the CPU time it got), so both are printed.
    auto row = [](const char* what, double wall, double cpu, const char* unit) {
      const int p = unit[0] == 'x' ? 2 : 1;
      std::printf("%-46s %10.*f%s %10.*f%s\n", what, p, wall, unit, p, cpu, unit);
    };
    std::printf("%-46s %11s %11s\n", "measure", "wall-clock", "per CPU-s");
    if (ts.steps_per_s > 0) {
      row("mujoco-testspeed <model> 20000 1: steps/s", ts.steps_per_s, ts.steps_per_cpu_s, " ");
    } else {
      std::printf("%-46s %11s\n", "mujoco-testspeed <model> 20000 1: steps/s", "not found");
    }
    row("bare mj_step loop (posture held): steps/s", bare.steps_per_s, bare.steps_per_cpu_s, " ");
    row("controller + mj_step only, same episodes: steps/s", plain.steps_per_s, plain.steps_per_cpu_s, " ");
    row("evaluations/s, 1 thread", one.evals_per_s, one.evals_per_cpu_s, " ");
    row("physics steps/s simulated in evaluations, 1 thread", one.steps_per_s, one.steps_per_cpu_s, " ");
    row("evaluations/s, 2 threads", two.evals_per_s, 2 * two.evals_per_cpu_s, " ");
    row("physics steps/s simulated in evaluations, 2 threads", two.steps_per_s, 2 * two.steps_per_cpu_s, " ");
    row("speed-up with 2 threads", two.evals_per_s / one.evals_per_s,
        2 * two.evals_per_cpu_s / one.evals_per_cpu_s, "x");
    if (ts.steps_per_s > 0) {
      // the like-for-like figure (target >= 0.95): one thread of ours against testspeed's one thread
      row("1-thread evaluation steps/s / testspeed", one.steps_per_s / ts.steps_per_s,
          one.steps_per_cpu_s / ts.steps_per_cpu_s, "x");
      row("controller + mj_step only / testspeed", plain.steps_per_s / ts.steps_per_s,
          plain.steps_per_cpu_s / ts.steps_per_cpu_s, "x");
      row("2-thread evaluation steps/s / testspeed", two.steps_per_s / ts.steps_per_s,
          2 * two.steps_per_cpu_s / ts.steps_per_cpu_s, "x");
    }
    row("1-thread evaluation steps/s / controller + mj_step only", one.steps_per_s / plain.steps_per_s,
        one.steps_per_cpu_s / plain.steps_per_cpu_s, "x");
    if (ts.steps_per_s > 0) {
      // The machine is shared: one pair of runs can differ by 30% from the next. Alternate testspeed
      // and 1-thread evaluations 5 times and report the median ratio.
      const std::vector<std::vector<double>> few(xs.begin(),
                                                 xs.begin() + std::min<std::size_t>(xs.size(), 40));
      std::vector<double> wall, cpu;
      for (int round = 0; round < 5; ++round) {
        const Testspeed t = run_testspeed(robot.config().model_file);
        const BatchFigures b = run_batch(robot, few, 1);
        wall.push_back(b.steps_per_s / t.steps_per_s);
        cpu.push_back(b.steps_per_cpu_s / t.steps_per_cpu_s);
      }
      std::sort(wall.begin(), wall.end());
      std::sort(cpu.begin(), cpu.end());
      row("1-thread evaluation / testspeed, median of 5", wall[2], cpu[2], "x");
      std::printf("%-46s %5.2f-%.2fx %5.2f-%.2fx\n", "  (range over the 5 rounds)", wall.front(), wall.back(),
                  cpu.front(), cpu.back());
    }
    std::printf("%-46s %10.1f%%\n", "share of evaluation time inside mj_step", 100 * one.physics_share);
    std::printf("%-46s %10.1f%%\n", "valid controllers", 100 * one.valid_share);
    std::printf(
        "(per CPU-s column for 2 threads: 2 x the figure per CPU-second, i.e. what 2 idle cores give)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
