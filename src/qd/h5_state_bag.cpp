#include "h5_state_bag.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "safeite/core/io.hpp"
#include "safeite/qd/archive_config.hpp"

namespace safeite::qd::h5 {

namespace {

// Longest vector a field may hold: the thresholds of the largest archive.
constexpr hsize_t kMaxValues = kMaxCells;
constexpr std::size_t kMaxText = std::size_t{16} << 20;

H5::StrType text_type(std::size_t size) {
  H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(size, 1));
  type.setStrpad(H5T_STR_NULLPAD);
  type.setCset(H5T_CSET_UTF8);
  return type;
}

struct Writer {
  H5::Group& g;
  const std::string& name;
  void operator()(const std::string& v) const {
    const H5::StrType type = text_type(v.size());
    std::vector<char> buf(type.getSize(), '\0');
    std::memcpy(buf.data(), v.data(), v.size());
    g.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, buf.data());
  }
  void operator()(std::uint64_t v) const {
    g.createAttribute(name, H5::PredType::NATIVE_UINT64, H5::DataSpace(H5S_SCALAR))
        .write(H5::PredType::NATIVE_UINT64, &v);
  }
  void operator()(double v) const {
    g.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
        .write(H5::PredType::NATIVE_DOUBLE, &v);
  }
  template <class T>
  void vector(const std::vector<T>& v, const H5::PredType& type) const {
    const hsize_t n = v.size();
    H5::DataSet ds = g.createDataSet(name, type, H5::DataSpace(1, &n));
    if (n > 0) ds.write(v.data(), type);
  }
  void operator()(const std::vector<double>& v) const { vector(v, H5::PredType::NATIVE_DOUBLE); }
  void operator()(const std::vector<std::uint64_t>& v) const { vector(v, H5::PredType::NATIVE_UINT64); }
};

void hash_raw(std::uint64_t& h, const void* data, std::size_t bytes) {
  h = io::fnv1a64(std::string_view(static_cast<const char*>(data), bytes), h);
}

struct Hasher {
  std::uint64_t& h;
  void operator()(const std::string& v) const {
    const std::uint64_t n = v.size();
    hash_raw(h, &n, sizeof n);
    hash_raw(h, v.data(), v.size());
  }
  void operator()(std::uint64_t v) const { hash_raw(h, &v, sizeof v); }
  void operator()(double v) const { hash_raw(h, &v, sizeof v); }
  template <class T>
  void operator()(const std::vector<T>& v) const {
    const std::uint64_t n = v.size();
    hash_raw(h, &n, sizeof n);
    hash_raw(h, v.data(), v.size() * sizeof(T));
  }
};

StateValue read_attribute(const H5::Group& g, const std::string& name, const std::string& where,
                          const std::function<void(const std::string&)>& fail) {
  H5::Attribute a = g.openAttribute(name);
  if (a.getSpace().getSimpleExtentNpoints() != 1) fail("attribute '" + where + name + "' is not a scalar");
  switch (a.getTypeClass()) {
    case H5T_STRING: {
      const H5::StrType type = a.getStrType();
      if (type.isVariableStr() || type.getSize() == 0 || type.getSize() > kMaxText)
        fail("attribute '" + where + name + "' is not a fixed-length text of a sane size");
      std::vector<char> buf(type.getSize(), '\0');
      a.read(type, buf.data());
      return std::string(buf.data(), ::strnlen(buf.data(), buf.size()));
    }
    case H5T_INTEGER: {
      std::uint64_t v = 0;
      a.read(H5::PredType::NATIVE_UINT64, &v);
      return v;
    }
    case H5T_FLOAT: {
      double v = 0.0;
      a.read(H5::PredType::NATIVE_DOUBLE, &v);
      if (!std::isfinite(v)) fail("attribute '" + where + name + "' is not finite");
      return v;
    }
    default:
      fail("attribute '" + where + name + "' is neither text nor a number");
  }
  return std::string();
}

StateValue read_dataset(const H5::Group& g, const std::string& name, const std::string& where,
                        const std::function<void(const std::string&)>& fail) {
  H5::DataSet ds = g.openDataSet(name);
  H5::DataSpace space = ds.getSpace();
  if (space.getSimpleExtentNdims() != 1) fail("dataset '" + where + name + "' is not 1-D");
  hsize_t n = 0;
  space.getSimpleExtentDims(&n);
  if (n > kMaxValues)
    fail("dataset '" + where + name + "' holds " + std::to_string(n) + " values (too many)");
  if (ds.getTypeClass() == H5T_FLOAT) {
    std::vector<double> v(n);
    if (n > 0) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
      fail("dataset '" + where + name + "' has non-finite values");
    return v;
  }
  if (ds.getTypeClass() != H5T_INTEGER) fail("dataset '" + where + name + "' is neither numbers nor counts");
  std::vector<std::uint64_t> v(n);
  if (n > 0) ds.read(v.data(), H5::PredType::NATIVE_UINT64);
  return v;
}

}  // namespace

void write_state_bag(H5::Group& group, const StateBag& bag) {
  for (const auto& [name, value] : bag.fields()) {
    const Writer write{group, name};
    std::visit(write, value);
  }
}

StateBag read_state_bag(const H5::Group& group, const std::string& where,
                        const std::function<void(const std::string&)>& fail) {
  std::vector<std::pair<std::string, StateValue>> fields;
  const int attrs = group.getNumAttrs();
  for (int i = 0; i < attrs; ++i) {
    const std::string name = group.openAttribute(static_cast<unsigned>(i)).getName();
    fields.emplace_back(name, read_attribute(group, name, where, fail));
  }
  const hsize_t objects = group.getNumObjs();
  for (hsize_t i = 0; i < objects; ++i) {
    const std::string name = group.getObjnameByIdx(i);
    if (group.childObjType(name) != H5O_TYPE_DATASET) fail("'" + where + name + "' is not a dataset");
    fields.emplace_back(name, read_dataset(group, name, where, fail));
  }
  std::sort(fields.begin(), fields.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  StateBag bag;
  for (auto& [name, value] : fields) bag.put(name, std::move(value));
  return bag;
}

std::uint64_t hash_state_bag(const StateBag& bag, std::uint64_t h) {
  std::vector<const std::pair<std::string, StateValue>*> sorted;
  for (const auto& f : bag.fields()) sorted.push_back(&f);
  std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->first < b->first; });
  const Hasher hash{h};
  for (const auto* f : sorted) {
    hash(f->first);
    std::visit(hash, f->second);
  }
  return h;
}

}  // namespace safeite::qd::h5
