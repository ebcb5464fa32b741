#include "safeite/dds/serve.hpp"

#include <chrono>
#include <deque>
#include <tuple>

#include "safeite/core/error.hpp"

namespace safeite::dds {

namespace {

using Clock = std::chrono::steady_clock;

using Key = std::tuple<std::string, std::int32_t, std::int32_t>;  // run id, trial, re-run
Key key_of(const RequestMessage& m) { return {m.run_id, m.trial, m.revalidation}; }

// Runs one request on the robot. A refusal (bad request, robot fault) is a result with ok false.
ResultMessage run(ite::Robot& robot, const RequestMessage& m) {
  ResultMessage r;
  r.run_id = m.run_id;
  r.trial = m.trial;
  r.revalidation = m.revalidation;
  r.robot = robot.name();
  try {
    ite::TrialRequest t;
    t.trial = m.trial;
    t.cell = m.cell;
    t.params = m.params;
    t.descriptor = m.descriptor;
    ite::Observation o;
    if (m.revalidation == 0) {
      o = robot.execute(t);
    } else {
      ite::RerunRequest rerun;
      rerun.rerun = m.revalidation;
      rerun.reruns = m.reruns;
      rerun.gait = t;
      o = robot.rerun(rerun);
    }
    r.ok = o.ok;
    r.speed = o.speed;
    r.safety = o.safety;
    r.message = o.message;
  } catch (const Error& e) {
    r.ok = false;
    r.message = std::string("request refused: ") + e.what();
  }
  return r;
}

}  // namespace

ServeReport serve(ite::Robot& robot, const ServeOptions& options, const std::atomic<bool>& stop) {
  Link link(Link::Side::kRobot, options.domain);
  ServeReport report;
  // The last answers, by request: a repeated request (the adapter's transient-local sample seen
  // again, a retry) gets its result again instead of a second run on the robot.
  std::deque<std::pair<Key, ResultMessage>> answered;
  bool session_seen = false;
  auto alone_since = Clock::now();
  while (!stop.load()) {
    for (const RequestMessage& m : link.take_requests(0.1)) {
      session_seen = true;
      ResultMessage r;
      bool repeat = false;
      for (const auto& [k, result] : answered) {
        if (k == key_of(m)) {
          r = result;
          repeat = true;
        }
      }
      if (!repeat) {
        r = run(robot, m);
        ++report.runs;
        answered.emplace_back(key_of(m), r);
        if (answered.size() > 64) answered.pop_front();
      }
      link.write(r);
      ++report.requests;
      if (options.on_answer) options.on_answer(m, r);
      if (options.max_requests > 0 && report.requests >= options.max_requests) return report;
    }
    if (link.peers() > 0) {
      alone_since = Clock::now();
    } else if (options.one_session && session_seen &&
               std::chrono::duration<double>(Clock::now() - alone_since).count() >= options.linger_s) {
      break;
    }
  }
  return report;
}

}  // namespace safeite::dds
