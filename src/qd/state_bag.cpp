#include "safeite/qd/state_bag.hpp"

#include "safeite/core/error.hpp"

namespace safeite::qd {

void StateBag::put(const std::string& name, StateValue value) {
  for (const auto& f : fields_) {
    if (f.first == name) throw InvalidArgument("state field '" + name + "' twice");
  }
  fields_.emplace_back(name, std::move(value));
}

const StateValue& StateBag::find(const std::string& name) const {
  for (const auto& f : fields_) {
    if (f.first == name) return f.second;
  }
  throw InvalidArgument("state field '" + name + "' is missing");
}

namespace {
template <class T>
const T& typed(const StateValue& v, const std::string& name, const char* what) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw InvalidArgument("state field '" + name + "' is not " + what);
}

template <class T>
const std::vector<T>& sized(const std::vector<T>& v, const std::string& name, std::size_t size) {
  if (v.size() != size) {
    throw InvalidArgument("state field '" + name + "' has " + std::to_string(v.size()) +
                          " values, expected " + std::to_string(size));
  }
  return v;
}
}  // namespace

std::uint64_t StateBag::count(const std::string& name) const {
  return typed<std::uint64_t>(find(name), name, "an integer");
}
double StateBag::number(const std::string& name) const { return typed<double>(find(name), name, "a number"); }
const std::string& StateBag::text(const std::string& name) const {
  return typed<std::string>(find(name), name, "a text");
}
const std::vector<double>& StateBag::numbers(const std::string& name) const {
  return typed<std::vector<double>>(find(name), name, "a list of numbers");
}
const std::vector<double>& StateBag::numbers(const std::string& name, std::size_t size) const {
  return sized(numbers(name), name, size);
}
const std::vector<std::uint64_t>& StateBag::counts(const std::string& name) const {
  return typed<std::vector<std::uint64_t>>(find(name), name, "a list of integers");
}
const std::vector<std::uint64_t>& StateBag::counts(const std::string& name, std::size_t size) const {
  return sized(counts(name), name, size);
}

}  // namespace safeite::qd
