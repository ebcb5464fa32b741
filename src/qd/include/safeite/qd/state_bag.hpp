#pragma once
// The named values an emitter, the scheduler or the threshold archive store in a checkpoint
// (the map file's /emitters group, docs/archive-format.md): each component writes its own fields
// and reads them back by name, so the file code never knows what an emitter holds.

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace safeite::qd {

// Scalars are stored as HDF5 attributes, vectors as 1-D datasets.
using StateValue =
    std::variant<std::string, std::uint64_t, double, std::vector<double>, std::vector<std::uint64_t>>;

class StateBag {
 public:
  // Fields keep the order they were put in; a name appears once (InvalidArgument otherwise).
  void put(const std::string& name, StateValue value);
  const std::vector<std::pair<std::string, StateValue>>& fields() const { return fields_; }
  bool empty() const { return fields_.empty(); }

  // Each throws InvalidArgument naming the field if it is missing or of another type; the vector
  // getters also if it does not hold `size` values.
  std::uint64_t count(const std::string& name) const;
  double number(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const std::vector<double>& numbers(const std::string& name, std::size_t size) const;
  const std::vector<std::uint64_t>& counts(const std::string& name, std::size_t size) const;
  // Any length.
  const std::vector<std::uint64_t>& counts(const std::string& name) const;
  const std::vector<double>& numbers(const std::string& name) const;

  bool operator==(const StateBag& other) const { return fields_ == other.fields_; }

 private:
  const StateValue& find(const std::string& name) const;
  std::vector<std::pair<std::string, StateValue>> fields_;
};

}  // namespace safeite::qd
