// For the browser test: `dashboard_fixture map MAP.h5` writes the synthetic map,
// `dashboard_fixture log MAP.h5 LOG.jsonl N [BUDGET ALGORITHM]` grows the log to N trials, with its
// summary once the budget (default 20) is spent (see fixture.hpp).
#include <cstdio>
#include <exception>
#include <string>

#include "fixture.hpp"

int main(int argc, char** argv) {
  try {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "map" && argc == 3) {
      safeite::dashboard::fixture::make_map(argv[2]);
    } else if (what == "log" && (argc == 5 || argc == 7)) {
      const int budget = argc == 7 ? std::stoi(argv[5]) : 20;
      safeite::dashboard::fixture::write_log(argv[2], argv[3], std::stoi(argv[4]), budget,
                                             argc == 7 ? argv[6] : "site");
    } else {
      std::fprintf(stderr,
                   "usage: dashboard_fixture map MAP.h5 | log MAP.h5 LOG.jsonl N [BUDGET ALGORITHM]\n");
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dashboard_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
