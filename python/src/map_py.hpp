#pragma once
// The C++ side of safeite.Map, shared with the Adapter and Robot bindings.

#include "bindings.hpp"
#include "from_apps.hpp"

#include <cstdint>
#include <vector>

namespace safeite::python {

struct PyMap {
  explicit PyMap(LoadedMap loaded);
  LoadedMap map;
  RowMatrix descriptors, measures, solutions;  // N rows, filled order
  Eigen::VectorXd objectives;
  std::vector<std::int64_t> cells;  // archive cell of each row
};

}  // namespace safeite::python
