#pragma once
// The C++ side of safeite.Map, shared with the Adapter and Robot bindings.

#include <cstdint>
#include <vector>

#include "bindings.hpp"
#include "from_apps.hpp"

namespace safeite::python {

struct PyMap {
  explicit PyMap(LoadedMap loaded);
  LoadedMap map;
  RowMatrix descriptors, measures, solutions;  // N rows, filled order
  Eigen::VectorXd objectives;
  std::vector<std::int64_t> cells;  // archive cell of each row
};

}  // namespace safeite::python
