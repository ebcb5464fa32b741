#include "safeite/qd/archive_file.hpp"

#include <H5Cpp.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <variant>

#include "h5_state_bag.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/version.hpp"

namespace safeite::qd {

namespace {

using Dims = std::vector<hsize_t>;

// ---- writing helpers ----

// Version 2 stores every text as a fixed-length, NUL-padded string (size = its byte length, at
// least 1). Variable-length strings live in HDF5's global heap, whose reader in HDF5 1.10 hangs
// or overruns memory on corrupt files (fuzz findings, docs/reliability.md); fixed-length text is
// stored inside the object headers and datasets, which HDF5 bounds-checks and checksums.
H5::StrType fixed_string_type(std::size_t size) {
  H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(size, 1));
  type.setStrpad(H5T_STR_NULLPAD);
  type.setCset(H5T_CSET_UTF8);
  return type;
}

// The strings packed into one NUL-padded buffer of n x width bytes.
std::vector<char> pack_strings(const std::vector<std::string>& values, std::size_t width) {
  std::vector<char> buf(values.size() * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
    std::memcpy(buf.data() + i * width, values[i].data(), values[i].size());
  return buf;
}

std::size_t max_length(const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  return width;
}

void write_attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  const H5::StrType type = fixed_string_type(value.size());
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  const std::vector<char> buf = pack_strings({value}, type.getSize());
  a.write(type, buf.data());
}

template <class T>
void write_attr(H5::H5Object& obj, const std::string& name, T value, const H5::PredType& type) {
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, &value);
}

void write_string_list_attr(H5::H5Object& obj, const std::string& name,
                            const std::vector<std::string>& values) {
  const H5::StrType type = fixed_string_type(max_length(values));
  const hsize_t n = values.size();
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(1, &n));
  if (n > 0) a.write(type, pack_strings(values, type.getSize()).data());
}

void write_string_list(H5::Group& g, const std::string& name, const std::vector<std::string>& values) {
  const H5::StrType type = fixed_string_type(max_length(values));
  const hsize_t n = values.size();
  H5::DataSet ds = g.createDataSet(name, type, H5::DataSpace(1, &n));
  if (n > 0) ds.write(pack_strings(values, type.getSize()).data(), type);
}

template <class T>
H5::DataSet write_data(H5::Group& g, const std::string& name, const std::vector<T>& data, const Dims& dims,
                       const H5::PredType& type) {
  H5::DataSet ds = g.createDataSet(name, type, H5::DataSpace(static_cast<int>(dims.size()), dims.data()));
  if (!data.empty()) ds.write(data.data(), type);
  return ds;
}

template <class T>
std::uint64_t hash_bytes(const std::vector<T>& v, std::uint64_t h) {
  return io::fnv1a64(std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)), h);
}

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;  // FNV-1a's initial value

// HDF5 storage of each number type the file uses.
template <class T>
struct H5Number;
template <>
struct H5Number<std::uint64_t> {
  static const H5::PredType& type() { return H5::PredType::NATIVE_UINT64; }
  static constexpr H5T_class_t kClass = H5T_INTEGER;
};
template <>
struct H5Number<std::int32_t> {
  static const H5::PredType& type() { return H5::PredType::NATIVE_INT32; }
  static constexpr H5T_class_t kClass = H5T_INTEGER;
};
template <>
struct H5Number<double> {
  static const H5::PredType& type() { return H5::PredType::NATIVE_DOUBLE; }
  static constexpr H5T_class_t kClass = H5T_FLOAT;
};
// MapElitesConfig's counts (std::size_t) are stored as UINT64 attributes.
static_assert(std::is_same_v<std::size_t, std::uint64_t>, "the schema stores std::size_t fields as uint64");

// ---- the schema: each group's fields listed once, walked by write, read and the digest ----
//
// A field is (name in the file, the member holding it); the member's type says how it is stored:
// std::string -> fixed-length text attribute, std::uint64_t -> UINT64 attribute, double -> DOUBLE
// attribute (finite on read), VariationKind -> its name as text, the invalid-reason tally -> JSON
// text (digested as (reason, count) pairs). The digest hashes the values in this order, without the
// names, so reordering or inserting a field changes every checksum: append, and bump the format
// version (docs/archive-format.md).

// /metadata attributes (its "extra" group follows them).
template <class Metadata, class Visit>
void metadata_fields(Metadata& m, Visit&& visit) {
  visit("config_yaml", m.config_yaml);
  visit("robot_model_hash", m.robot_model_hash);
  visit("seed", m.seed);
  visit("evaluations", m.evaluations);
  visit("invalid_evaluations", m.invalid_evaluations);
  visit("software_version", m.software_version);
  visit("created_utc", m.created_utc);
}

// /map_elites attributes (checkpoints only): the MAP-Elites state, then its config.
template <class State, class Config, class Visit>
void map_elites_fields(State& s, Config& c, Visit&& visit) {
  visit("rng_state", s.rng_state);
  visit("evaluations", s.evaluations);
  visit("invalid_evaluations", s.invalid_evaluations);
  visit("batches", s.batches);
  visit("invalid_reasons", s.invalid_reasons);
  visit("initial_batch", c.initial_batch);
  visit("batch_size", c.batch_size);
  visit("variation_operator", c.variation.kind);
  visit("sigma", c.variation.sigma);
  visit("rate", c.variation.rate);
  visit("eta", c.variation.eta);
  visit("iso_sigma", c.variation.iso_sigma);
  visit("line_sigma", c.variation.line_sigma);
}

// /elites datasets, one row per elite: 1 column, or one per descriptor dimension, measure or gene;
// kLabelled ones carry a "names" attribute naming their columns.
enum class Columns { kOne, kDescriptor, kMeasures, kSolution };
enum class Labels { kNone, kLabelled };

struct EliteArrays {
  bool grid = true;  // a CVT archive's cells have no coords
  std::vector<std::uint64_t> cell;
  std::vector<std::int32_t> coords;
  std::vector<double> descriptor, objective, measures, solution;
  std::vector<std::uint64_t> eval_index;

  std::uint64_t checksum() const;
};

template <class Arrays, class Visit>
void elite_fields(Arrays& a, Visit&& visit) {
  visit("cell", a.cell, Columns::kOne, Labels::kNone);
  if (a.grid) visit("coords", a.coords, Columns::kDescriptor, Labels::kNone);
  visit("descriptor", a.descriptor, Columns::kDescriptor, Labels::kLabelled);
  visit("objective", a.objective, Columns::kOne, Labels::kNone);
  visit("measures", a.measures, Columns::kMeasures, Labels::kLabelled);
  visit("solution", a.solution, Columns::kSolution, Labels::kNone);
  visit("eval_index", a.eval_index, Columns::kOne, Labels::kNone);
}

// The shapes of the /elites datasets of an archive with n elites, and their column names.
struct EliteShape {
  hsize_t n, nd, nm, ns;
  std::vector<std::string> descriptor_names, measure_names;

  EliteShape(const ArchiveConfig& c, hsize_t elites, hsize_t solution_dim)
      : n(elites), nd(c.dimensions.size()), nm(c.measure_names.size()), ns(solution_dim) {
    for (const auto& d : c.dimensions) descriptor_names.push_back(d.name);
    measure_names = c.measure_names;
  }
  Dims dims(Columns c) const {
    switch (c) {
      case Columns::kDescriptor:
        return {n, nd};
      case Columns::kMeasures:
        return {n, nm};
      case Columns::kSolution:
        return {n, ns};
      case Columns::kOne:
        break;
    }
    return {n};
  }
  const std::vector<std::string>& names(Columns c) const {
    return c == Columns::kMeasures ? measure_names : descriptor_names;
  }
};

// FNV-1a over the raw bytes of the elite arrays, in file order: detects corrupted data that HDF5
// (which checksums metadata but not raw data) would not.
std::uint64_t EliteArrays::checksum() const {
  std::uint64_t h = kFnvOffset;
  elite_fields(*this, [&h](const char*, const auto& v, Columns, Labels) { h = hash_bytes(v, h); });
  return h;
}

void check_extra(const ArchiveMetadata& m) {
  for (const auto& [key, value] : m.extra) {
    if (key.empty() || key.find('/') != std::string::npos || key.find('.') != std::string::npos) {
      throw InvalidArgument("archive metadata: extra key '" + key + "' must be non-empty without '/' or '.'");
    }
    if (const double* d = std::get_if<double>(&value); d && !std::isfinite(*d)) {
      throw InvalidArgument("archive metadata: extra value '" + key + "' is not finite");
    }
  }
}

void hash_string(std::uint64_t& h, const std::string& s) {
  const std::uint64_t n = s.size();
  h = io::fnv1a64(std::string_view(reinterpret_cast<const char*>(&n), sizeof n), h);
  h = io::fnv1a64(s, h);
}

void hash_u64(std::uint64_t& h, std::uint64_t v) {
  h = io::fnv1a64(std::string_view(reinterpret_cast<const char*>(&v), sizeof v), h);
}

void hash_double(std::uint64_t& h, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  hash_u64(h, bits);
}

using ReasonCounts = std::map<std::string, std::uint64_t>;

// The schema's visitors: one field's digest, write and read.
struct FieldHasher {
  std::uint64_t& h;
  void operator()(const char*, const std::string& v) const { hash_string(h, v); }
  void operator()(const char*, std::uint64_t v) const { hash_u64(h, v); }
  void operator()(const char*, double v) const { hash_double(h, v); }
  void operator()(const char*, VariationKind v) const { hash_string(h, variation_kind_name(v)); }
  void operator()(const char*, const ReasonCounts& reasons) const {
    for (const auto& [reason, count] : reasons) {
      hash_string(h, reason);
      hash_u64(h, count);
    }
  }
};

struct AttrWriter {
  H5::H5Object& obj;
  void operator()(const char* name, const std::string& v) const { write_attr(obj, name, v); }
  void operator()(const char* name, std::uint64_t v) const {
    write_attr(obj, name, v, H5::PredType::NATIVE_UINT64);
  }
  void operator()(const char* name, double v) const { write_attr(obj, name, v, H5::PredType::NATIVE_DOUBLE); }
  void operator()(const char* name, VariationKind v) const {
    write_attr(obj, name, std::string(variation_kind_name(v)));
  }
  void operator()(const char* name, const ReasonCounts& v) const {
    write_attr(obj, name, nlohmann::json(v).dump());
  }
};

EliteArrays elite_arrays(const Archive& archive) {
  EliteArrays a;
  a.grid = !archive.is_cvt();
  const std::size_t nd = archive.descriptor_dim(), nm = archive.measure_dim(), ns = archive.solution_dim();
  for (const std::size_t c : archive.filled_cells()) {
    a.cell.push_back(c);
    if (a.grid) {
      for (int b : archive.cell_coords(c)) a.coords.push_back(b);
    }
    a.descriptor.insert(a.descriptor.end(), archive.descriptor_data(c), archive.descriptor_data(c) + nd);
    a.objective.push_back(archive.objective(c));
    a.measures.insert(a.measures.end(), archive.measures_data(c), archive.measures_data(c) + nm);
    a.solution.insert(a.solution.end(), archive.solution_data(c), archive.solution_data(c) + ns);
    a.eval_index.push_back(archive.eval_index(c));
  }
  return a;
}

// FNV-1a digest of everything the file holds (grid, elites, metadata, state), stored in the root
// attribute "checksum": HDF5 checksums its object headers but not raw data (the elite arrays and
// the string datasets), so this is what catches flipped bits there.
// The emitters of a checkpoint that has them (format version 4): their config as YAML text and
// their state.
struct EmittersPart {
  std::string config_yaml;
  EmitterCheckpoint state;
};

std::uint64_t content_digest(const Archive& archive, const ArchiveMetadata& m, const MapElitesConfig* c,
                             const MapElitesState* s, const EmittersPart* e) {
  std::uint64_t h = kFnvOffset;
  hash_string(h, to_yaml(archive.config()));
  hash_u64(h, archive.solution_dim());
  hash_u64(h, elite_arrays(archive).checksum());
  // Version 3: a CVT archive's centroids (nothing for a grid, whose digest is version 2's).
  if (archive.is_cvt()) hash_u64(h, hash_bytes(archive.centroids(), kFnvOffset));
  const FieldHasher hash{h};
  metadata_fields(m, hash);
  for (const auto& entry : m.extra) {
    hash_string(h, entry.first);
    std::visit([&hash](const auto& v) { hash("", v); }, entry.second);
  }
  if (s != nullptr && c != nullptr) map_elites_fields(*s, *c, hash);
  // Version 4: the emitters (nothing without them, whose digest is version 3's).
  if (e != nullptr) {
    hash_string(h, e->config_yaml);
    h = h5::hash_state_bag(e->state.scheduler, h);
    for (const StateBag& bag : e->state.emitters) h = h5::hash_state_bag(bag, h);
    h = h5::hash_state_bag(e->state.thresholds, h);
  }
  return h;
}

void write_emitters(H5::H5File& file, const EmittersPart& e) {
  H5::Group g = file.createGroup("emitters");
  write_attr(g, "config_yaml", e.config_yaml);
  write_attr(g, "count", static_cast<std::uint64_t>(e.state.emitters.size()), H5::PredType::NATIVE_UINT64);
  H5::Group scheduler = g.createGroup("scheduler");
  h5::write_state_bag(scheduler, e.state.scheduler);
  for (std::size_t i = 0; i < e.state.emitters.size(); ++i) {
    H5::Group one = g.createGroup("emitter_" + std::to_string(i));
    h5::write_state_bag(one, e.state.emitters[i]);
  }
  H5::Group thresholds = g.createGroup("thresholds");
  h5::write_state_bag(thresholds, e.state.thresholds);
}

void write_grid(H5::H5File& file, const Archive& archive) {
  const ArchiveConfig& cfg = archive.config();
  const hsize_t nd = archive.descriptor_dim();
  H5::Group g = file.createGroup("grid");
  write_attr(g, "solution_dim", static_cast<std::uint64_t>(archive.solution_dim()),
             H5::PredType::NATIVE_UINT64);
  write_attr(g, "num_cells", static_cast<std::uint64_t>(archive.num_cells()), H5::PredType::NATIVE_UINT64);
  write_attr(g, "replacement_rule", std::string(replacement_rule_name(cfg.rule)));
  write_attr(g, "epsilon", cfg.epsilon, H5::PredType::NATIVE_DOUBLE);
  write_attr(g, "qd_score_offset", cfg.qd_score_offset, H5::PredType::NATIVE_DOUBLE);
  std::vector<std::string> names;
  std::vector<std::int32_t> bins;
  std::vector<double> lower, upper;
  for (const auto& d : cfg.dimensions) {
    names.push_back(d.name);
    bins.push_back(d.bins);
    lower.push_back(d.lower);
    upper.push_back(d.upper);
  }
  write_string_list(g, "names", names);
  write_attr(g, "archive_type", std::string(archive_type_name(cfg.type)));
  if (archive.is_cvt()) {
    write_attr(g, "cvt_samples", static_cast<std::uint64_t>(cfg.cvt.samples), H5::PredType::NATIVE_UINT64);
    write_attr(g, "cvt_iterations", static_cast<std::uint64_t>(cfg.cvt.iterations),
               H5::PredType::NATIVE_UINT64);
    H5::DataSet c = write_data(g, "centroids", archive.centroids(), {archive.num_cells(), nd},
                               H5::PredType::NATIVE_DOUBLE);
    write_string_list_attr(c, "names", names);
  } else {
    write_data(g, "bins", bins, {nd}, H5::PredType::NATIVE_INT32);
  }
  write_data(g, "lower", lower, {nd}, H5::PredType::NATIVE_DOUBLE);
  write_data(g, "upper", upper, {nd}, H5::PredType::NATIVE_DOUBLE);
  write_string_list(g, "measure_names", cfg.measure_names);
}

void write_elites(H5::H5File& file, const Archive& archive) {
  const EliteArrays a = elite_arrays(archive);
  const EliteShape shape(archive.config(), archive.size(), archive.solution_dim());
  H5::Group g = file.createGroup("elites");
  write_attr(g, "count", static_cast<std::uint64_t>(archive.size()), H5::PredType::NATIVE_UINT64);
  elite_fields(a, [&](const char* name, const auto& data, Columns cols, Labels labels) {
    using T = typename std::decay_t<decltype(data)>::value_type;
    H5::DataSet ds = write_data(g, name, data, shape.dims(cols), H5Number<T>::type());
    if (labels == Labels::kLabelled) write_string_list_attr(ds, "names", shape.names(cols));
  });
}

void write_metadata(H5::H5File& file, const ArchiveMetadata& meta) {
  H5::Group g = file.createGroup("metadata");
  metadata_fields(meta, AttrWriter{g});
  H5::Group extra = g.createGroup("extra");
  const AttrWriter write{extra};
  for (const auto& entry : meta.extra) {
    std::visit([&](const auto& v) { write(entry.first.c_str(), v); }, entry.second);
  }
}

void write_file(const std::string& path, const Archive& archive, const ArchiveMetadata& meta_in,
                const MapElitesConfig* me_config, const MapElitesState* state, const EmittersPart* emitters) {
  H5::FileAccPropList fapl;
  // Object headers with checksums (HDF5 >= 1.8 format), readable by h5py.
  fapl.setLibverBounds(H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  H5::H5File file(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, fapl);
  ArchiveMetadata meta = meta_in;
  meta.software_version = kVersion;
  meta.created_utc = io::utc_timestamp();
  write_attr(file, "format", std::string(kArchiveFormat));
  write_attr(file, "checksum", io::hex64(content_digest(archive, meta, me_config, state, emitters)));
  // The oldest version that holds the content: a file without emitters stays readable by builds
  // that read version 3.
  const std::int32_t version =
      emitters != nullptr ? kArchiveFormatVersion : kArchiveFormatVersionWithoutEmitters;
  write_attr(file, "format_version", version, H5::PredType::NATIVE_INT32);
  write_grid(file, archive);
  write_elites(file, archive);
  write_metadata(file, meta);
  if (state != nullptr) {
    H5::Group g = file.createGroup("map_elites");
    map_elites_fields(*state, *me_config, AttrWriter{g});
  }
  if (emitters != nullptr) write_emitters(file, *emitters);
  file.close();
}

void save_atomic(const std::string& path, const Archive& archive, const ArchiveMetadata& meta,
                 const MapElitesConfig* me_config, const MapElitesState* state,
                 const EmittersPart* emitters) {
  check_extra(meta);
  H5::Exception::dontPrint();
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    write_file(tmp, archive, meta, me_config, state, emitters);
  } catch (const H5::Exception& e) {
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot write archive (HDF5: " + e.getDetailMsg() + ")");
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    std::remove(tmp.c_str());
    throw IoError(tmp + ": fsync failed: " + std::strerror(errno));
  }
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot rename temporary file into place: " + why);
  }
  io::fsync_directory_of(path);
}

// ---- reading helpers: every failure becomes an IoError naming the file and the object ----

// Text per string attribute or dataset; generous (a resolved config is a few kB) but it keeps a
// corrupt size field from asking for gigabytes.
constexpr std::size_t kMaxTextBytes = std::size_t{16} << 20;

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const { throw IoError(path_ + ": " + what); }

  std::string string_attr(const H5::H5Object& obj, const std::string& where, const std::string& name) const {
    if (!obj.attrExists(name)) fail("missing attribute '" + where + name + "'");
    H5::Attribute a = obj.openAttribute(name);
    if (a.getTypeClass() != H5T_STRING) fail("attribute '" + where + name + "' is not a string");
    if (a.getSpace().getSimpleExtentNpoints() != 1)
      fail("attribute '" + where + name + "' is not a single string");
    const H5::StrType type = a.getStrType();
    const std::size_t width = checked_width(type, 1, "attribute '" + where + name + "'");
    std::vector<char> buf(width, '\0');
    a.read(type, buf.data());  // the file's own type: HDF5 does not convert between character sets
    return unpack_strings(buf, width, 1).front();
  }

  template <class T>
  T number_attr(const H5::H5Object& obj, const std::string& where, const std::string& name,
                const H5::PredType& type, H5T_class_t cls) const {
    if (!obj.attrExists(name)) fail("missing attribute '" + where + name + "'");
    H5::Attribute a = obj.openAttribute(name);
    if (a.getTypeClass() != cls || a.getSpace().getSimpleExtentNpoints() != 1) {
      fail("attribute '" + where + name + "' has the wrong type");
    }
    T value{};
    a.read(type, &value);
    return value;
  }

  std::uint64_t u64_attr(const H5::H5Object& obj, const std::string& where, const std::string& name) const {
    return number_attr<std::uint64_t>(obj, where, name, H5::PredType::NATIVE_UINT64, H5T_INTEGER);
  }
  double double_attr(const H5::H5Object& obj, const std::string& where, const std::string& name) const {
    const double v = number_attr<double>(obj, where, name, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
    if (!std::isfinite(v)) fail("attribute '" + where + name + "' is not finite");
    return v;
  }

  H5::Group group(const H5::H5Location& parent, const std::string& name) const {
    if (!parent.nameExists(name)) fail("missing group '/" + name + "'");
    return parent.openGroup(name);
  }

  // Opens a dataset and checks its shape (a dimension of kAny matches anything).
  H5::DataSet dataset(const H5::Group& g, const std::string& gname, const std::string& name, const Dims& dims,
                      H5T_class_t cls) const {
    const std::string where = "/" + gname + "/" + name;
    if (!g.nameExists(name)) fail("missing dataset '" + where + "'");
    H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() != cls) fail("dataset '" + where + "' has the wrong type");
    H5::DataSpace space = ds.getSpace();
    const int rank = space.getSimpleExtentNdims();
    Dims got(static_cast<std::size_t>(rank));
    space.getSimpleExtentDims(got.data());
    if (got != dims) {
      std::string want, have;
      for (auto d : dims) want += (want.empty() ? "" : ", ") + std::to_string(d);
      for (auto d : got) have += (have.empty() ? "" : ", ") + std::to_string(d);
      fail("dataset '" + where + "' has shape [" + have + "], expected [" + want + "]");
    }
    return ds;
  }

  template <class T>
  std::vector<T> read(const H5::Group& g, const std::string& gname, const std::string& name, const Dims& dims,
                      const H5::PredType& type, H5T_class_t cls) const {
    H5::DataSet ds = dataset(g, gname, name, dims, cls);
    std::size_t count = 1;
    for (auto d : dims) count *= d;
    std::vector<T> out(count);
    if (count > 0) ds.read(out.data(), type);
    return out;
  }

  std::vector<std::string> read_strings(const H5::Group& g, const std::string& gname, const std::string& name,
                                        hsize_t n) const {
    H5::DataSet ds = dataset(g, gname, name, {n}, H5T_STRING);
    const H5::StrType type = ds.getStrType();
    const std::size_t width = checked_width(type, n, "dataset '/" + gname + "/" + name + "'");
    if (n == 0) return {};
    std::vector<char> buf(n * width, '\0');
    ds.read(buf.data(), type);
    return unpack_strings(buf, width, n);
  }

  // The byte width of a fixed-length string type; refuses variable-length strings (never read:
  // see fixed_string_type) and widths that would make `count` strings exceed kMaxTextBytes.
  std::size_t checked_width(const H5::StrType& type, hsize_t count, const std::string& what) const {
    if (type.isVariableStr()) {
      fail(what + " is a variable-length string; safe-ite map format version " +
           std::to_string(kArchiveFormatVersion) + " stores fixed-length strings only");
    }
    const std::size_t width = type.getSize();
    if (width == 0 || (count > 0 && width > kMaxTextBytes / count)) {
      fail(what + " claims strings of " + std::to_string(width) + " bytes (limit " +
           std::to_string(kMaxTextBytes) + " bytes of text per object)");
    }
    return width;
  }

  static std::vector<std::string> unpack_strings(const std::vector<char>& buf, std::size_t width, hsize_t n) {
    std::vector<std::string> out;
    for (hsize_t i = 0; i < n; ++i) {
      const char* p = buf.data() + i * width;
      out.emplace_back(p, ::strnlen(p, width));
    }
    return out;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

bool all_finite(const std::vector<double>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// One field of the schema read from its group ("where" is the group's path with a trailing '/').
struct AttrReader {
  const Reader& r;
  const H5::H5Object& obj;
  std::string where;

  void operator()(const char* name, std::string& v) const { v = r.string_attr(obj, where, name); }
  void operator()(const char* name, std::uint64_t& v) const { v = r.u64_attr(obj, where, name); }
  void operator()(const char* name, double& v) const { v = r.double_attr(obj, where, name); }
  void operator()(const char* name, VariationKind& v) const {
    try {
      v = parse_variation_kind(r.string_attr(obj, where, name));
    } catch (const InvalidArgument& e) {
      r.fail(where.substr(0, where.size() - 1) + ": " + e.what());
    }
  }
  void operator()(const char* name, ReasonCounts& v) const {
    try {
      v = nlohmann::json::parse(r.string_attr(obj, where, name)).get<ReasonCounts>();
    } catch (const nlohmann::json::exception& e) {
      r.fail(where + name + ": " + e.what());
    }
  }
};

// Format and version first, so that a foreign file gets a message about what it is. The version
// is read before the format text so that a version-1 file (variable-length strings, which this
// reader never touches) gets a message saying how to convert it.
int check_format(const Reader& r, const H5::H5File& file) {
  if (!file.attrExists("format")) r.fail("not a safe-ite map (no 'format' attribute on '/')");
  std::int32_t version = -1;
  if (file.attrExists("format_version")) {
    version =
        r.number_attr<std::int32_t>(file, "/", "format_version", H5::PredType::NATIVE_INT32, H5T_INTEGER);
  }
  if (version == 1) {
    r.fail("archive format version 1 (variable-length strings) is no longer read by safe-ite " +
           std::string(kVersion) +
           "; convert the file with scripts/convert_archive_v1.py (docs/archive-format.md)");
  }
  if (file.openAttribute("format").getTypeClass() == H5T_STRING &&
      file.openAttribute("format").getStrType().isVariableStr()) {
    r.fail(
        "not a safe-ite map (its 'format' attribute is variable-length text; safe-ite maps store "
        "fixed-length text)");
  }
  const std::string format = r.string_attr(file, "/", "format");
  if (format != kArchiveFormat) {
    r.fail("not a safe-ite map (format attribute is '" + format + "', expected '" + kArchiveFormat + "')");
  }
  if (version < kOldestReadFormatVersion || version > kArchiveFormatVersion) {
    r.fail("unsupported archive format version " + std::to_string(version) + " (this build of safe-ite " +
           kVersion + " reads versions " + std::to_string(kOldestReadFormatVersion) + " to " +
           std::to_string(kArchiveFormatVersion) + ")");
  }
  return version;
}

// The length of the 1-D dataset /grid/<name>.
hsize_t list_length(const Reader& r, const H5::Group& grid, const std::string& name) {
  const std::string where = "/grid/" + name;
  if (!grid.nameExists(name)) r.fail("missing dataset '" + where + "'");
  H5::DataSpace space = grid.openDataSet(name).getSpace();
  if (space.getSimpleExtentNdims() != 1) r.fail("dataset '" + where + "' must be 1-D");
  hsize_t n = 0;
  space.getSimpleExtentDims(&n);
  return n;
}

// The archive type (version 3's /grid/archive_type; a version-2 file is a grid) and, for a CVT,
// its k-means parameters.
void read_archive_type(const Reader& r, const H5::Group& grid, int version, ArchiveConfig& cfg) {
  if (version < 3) return;
  try {
    cfg.type = parse_archive_type(r.string_attr(grid, "/grid/", "archive_type"));
  } catch (const InvalidArgument& e) {
    r.fail(std::string("/grid/archive_type: ") + e.what());
  }
  if (!cfg.is_cvt()) return;
  cfg.cvt.samples = r.u64_attr(grid, "/grid/", "cvt_samples");
  const std::uint64_t iterations = r.u64_attr(grid, "/grid/", "cvt_iterations");
  if (iterations > static_cast<std::uint64_t>(kMaxCvtIterations))
    r.fail("/grid/cvt_iterations is out of range");
  cfg.cvt.iterations = static_cast<int>(iterations);
}

// The grid's dimensions and measure names (a CVT archive's bins are all 1: it has none).
ArchiveConfig read_grid_dimensions(const Reader& r, const H5::Group& grid, int version) {
  const hsize_t nd = list_length(r, grid, "names");
  if (nd == 0) r.fail("the grid has no dimension");
  ArchiveConfig cfg;
  read_archive_type(r, grid, version, cfg);
  const auto names = r.read_strings(grid, "grid", "names", nd);
  const auto bins = cfg.is_cvt() ? std::vector<std::int32_t>(nd, 1)
                                 : r.read<std::int32_t>(grid, "grid", "bins", {nd},
                                                        H5::PredType::NATIVE_INT32, H5T_INTEGER);
  const auto lower = r.read<double>(grid, "grid", "lower", {nd}, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  const auto upper = r.read<double>(grid, "grid", "upper", {nd}, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  for (hsize_t i = 0; i < nd; ++i) cfg.dimensions.push_back({names[i], bins[i], lower[i], upper[i]});
  const hsize_t nm = list_length(r, grid, "measure_names");
  cfg.measure_names = r.read_strings(grid, "grid", "measure_names", nm);
  return cfg;
}

// An empty archive with the file's grid (or CVT centroids).
Archive read_grid(const Reader& r, const H5::H5File& file, int version) {
  H5::Group grid = r.group(file, "grid");
  ArchiveConfig cfg = read_grid_dimensions(r, grid, version);
  // A CVT's cell count is its centroid count: the num_cells attribute, checked against the
  // centroids' shape when they are read below.
  if (cfg.is_cvt()) cfg.cvt.centroids = r.u64_attr(grid, "/grid/", "num_cells");
  try {
    cfg.rule = parse_replacement_rule(r.string_attr(grid, "/grid/", "replacement_rule"));
  } catch (const InvalidArgument& e) {
    r.fail(std::string("/grid: ") + e.what());
  }
  cfg.epsilon = r.double_attr(grid, "/grid/", "epsilon");
  cfg.qd_score_offset = r.double_attr(grid, "/grid/", "qd_score_offset");
  try {
    validate(cfg);
  } catch (const InvalidArgument& e) {
    r.fail(std::string("invalid grid: ") + e.what());
  }
  const std::uint64_t num_cells = r.u64_attr(grid, "/grid/", "num_cells");
  if (num_cells != cfg.num_cells()) {
    r.fail("/grid/num_cells is " + std::to_string(num_cells) + " but the bins give " +
           std::to_string(cfg.num_cells()) + " cells");
  }
  const std::uint64_t ns = r.u64_attr(grid, "/grid/", "solution_dim");
  if (ns == 0 || ns > (1u << 20)) r.fail("/grid/solution_dim is " + std::to_string(ns));
  std::vector<double> centroids;
  if (cfg.is_cvt()) {
    centroids = r.read<double>(grid, "grid", "centroids", {num_cells, cfg.descriptor_dim()},
                               H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  }
  try {
    return Archive(cfg, ns, std::move(centroids));
  } catch (const InvalidArgument& e) {
    r.fail(std::string("/grid: ") + e.what());
  }
}

// Inserts row i of the elite arrays into `archive` after checking it against the grid.
void insert_elite_row(const Reader& r, const EliteArrays& a, std::uint64_t i, Archive& archive) {
  const std::size_t nd = archive.descriptor_dim(), nm = archive.measure_dim(), ns = archive.solution_dim();
  const std::uint64_t num_cells = archive.num_cells();
  Elite e;
  e.cell = a.cell[i];
  const std::string row = "elite row " + std::to_string(i) + " (cell " + std::to_string(e.cell) + ")";
  if (e.cell >= num_cells) r.fail(row + ": cell index out of range [0, " + std::to_string(num_cells) + ")");
  if (archive.occupied(e.cell)) r.fail(row + ": cell appears twice");
  if (a.grid) {
    const std::vector<int> coords(a.coords.begin() + i * nd, a.coords.begin() + (i + 1) * nd);
    if (coords != archive.cell_coords(e.cell)) r.fail(row + ": coords do not match the cell index");
  }
  e.descriptor.assign(a.descriptor.begin() + i * nd, a.descriptor.begin() + (i + 1) * nd);
  if (archive.cell_index(e.descriptor.data()) != e.cell) r.fail(row + ": descriptor is not in this cell");
  e.objective = a.objective[i];
  e.measures.assign(a.measures.begin() + i * nm, a.measures.begin() + (i + 1) * nm);
  e.solution.assign(a.solution.begin() + i * ns, a.solution.begin() + (i + 1) * ns);
  for (double x : e.solution) {
    if (x < 0.0 || x > 1.0) r.fail(row + ": solution value outside [0, 1]");
  }
  e.eval_index = a.eval_index[i];
  archive.insert_elite(e);
}

void read_elites(const Reader& r, const H5::H5File& file, Archive& archive) {
  H5::Group eg = r.group(file, "elites");
  const std::uint64_t n = r.u64_attr(eg, "/elites/", "count");
  if (n > archive.num_cells()) {
    r.fail("/elites/count is " + std::to_string(n) + ", more than the " +
           std::to_string(archive.num_cells()) + " cells");
  }
  const EliteShape shape(archive.config(), n, archive.solution_dim());
  EliteArrays a;
  a.grid = !archive.is_cvt();
  elite_fields(a, [&](const char* name, auto& data, Columns cols, Labels) {
    using T = typename std::decay_t<decltype(data)>::value_type;
    data = r.read<T>(eg, "elites", name, shape.dims(cols), H5Number<T>::type(), H5Number<T>::kClass);
  });
  if (!all_finite(a.descriptor) || !all_finite(a.objective) || !all_finite(a.measures) ||
      !all_finite(a.solution)) {
    r.fail("corrupt elite data: non-finite values");
  }
  for (std::uint64_t i = 0; i < n; ++i) insert_elite_row(r, a, i, archive);
}

ArchiveMetadata read_metadata(const Reader& r, const H5::H5File& file) {
  H5::Group mg = r.group(file, "metadata");
  ArchiveMetadata m;
  metadata_fields(m, AttrReader{r, mg, "/metadata/"});
  if (m.invalid_evaluations > m.evaluations) r.fail("/metadata: more invalid evaluations than evaluations");
  H5::Group extra = r.group(mg, "extra");
  const int nattrs = extra.getNumAttrs();
  for (int i = 0; i < nattrs; ++i) {
    H5::Attribute attr = extra.openAttribute(static_cast<unsigned>(i));
    const std::string key = attr.getName();
    if (attr.getTypeClass() == H5T_STRING) {
      m.extra[key] = r.string_attr(extra, "/metadata/extra/", key);
    } else if (attr.getTypeClass() == H5T_FLOAT) {
      m.extra[key] = r.double_attr(extra, "/metadata/extra/", key);
    } else {
      r.fail("attribute '/metadata/extra/" + key + "' is neither a number nor a string");
    }
  }
  return m;
}

// The MAP-Elites state and config of a checkpoint (nothing for a plain archive).
void read_map_elites(const Reader& r, const H5::H5File& file, ArchiveFile& out) {
  if (!file.nameExists("map_elites")) return;
  H5::Group g = file.openGroup("map_elites");
  MapElitesState s;
  MapElitesConfig c;
  map_elites_fields(s, c, AttrReader{r, g, "/map_elites/"});
  try {
    Rng check;
    check.set_state(s.rng_state);
  } catch (const InvalidArgument& e) {
    r.fail(std::string("/map_elites/rng_state: ") + e.what());
  }
  if (s.invalid_evaluations > s.evaluations) r.fail("/map_elites: more invalid evaluations than evaluations");
  const Archive& archive = out.archive;
  for (const std::size_t cell : archive.filled_cells()) {
    if (archive.eval_index(cell) >= s.evaluations) {
      r.fail("cell " + std::to_string(cell) + ": eval index " + std::to_string(archive.eval_index(cell)) +
             " is not below the " + std::to_string(s.evaluations) + " evaluations done");
    }
  }
  try {
    validate(c);
  } catch (const InvalidArgument& e) {
    r.fail(std::string("/map_elites: ") + e.what());
  }
  out.map_elites_config = c;
  out.map_elites_state = s;
}

// The /emitters group of a version-4 checkpoint: the config goes into out.map_elites_config.
std::optional<EmittersPart> read_emitters(const Reader& r, const H5::H5File& file, int version,
                                          ArchiveFile& out) {
  if (version < 4 || !file.nameExists("emitters")) return std::nullopt;
  if (!out.map_elites_config) r.fail("/emitters without /map_elites");
  H5::Group g = file.openGroup("emitters");
  EmittersPart e;
  e.config_yaml = r.string_attr(g, "/emitters/", "config_yaml");
  try {
    parse_emitters_yaml(e.config_yaml, *out.map_elites_config);
  } catch (const Error& ex) {
    r.fail(std::string("/emitters/config_yaml: ") + ex.what());
  }
  const std::uint64_t count = r.u64_attr(g, "/emitters/", "count");
  if (count != out.map_elites_config->emitter_pool().size())
    r.fail("/emitters/count is " + std::to_string(count) + " but the config has " +
           std::to_string(out.map_elites_config->emitter_pool().size()) + " emitters");
  const auto fail = [&r](const std::string& what) { r.fail(what); };
  try {
    e.state.scheduler = h5::read_state_bag(r.group(g, "scheduler"), "/emitters/scheduler/", fail);
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::string name = "emitter_" + std::to_string(i);
      e.state.emitters.push_back(h5::read_state_bag(r.group(g, name), "/emitters/" + name + "/", fail));
    }
    e.state.thresholds = h5::read_state_bag(r.group(g, "thresholds"), "/emitters/thresholds/", fail);
  } catch (const InvalidArgument& ex) {
    r.fail(std::string("/emitters: ") + ex.what());
  }
  out.emitter_state = e.state;
  return e;
}

ArchiveFile read_file(const Reader& r, const H5::H5File& file) {
  const int version = check_format(r, file);
  ArchiveFile out{read_grid(r, file, version), {}, std::nullopt, std::nullopt, std::nullopt};
  read_elites(r, file, out.archive);
  out.metadata = read_metadata(r, file);
  read_map_elites(r, file, out);
  const std::optional<EmittersPart> emitters = read_emitters(r, file, version, out);
  const std::string stored = r.string_attr(file, "/", "checksum");
  const std::string computed = io::hex64(content_digest(
      out.archive, out.metadata, out.map_elites_config ? &*out.map_elites_config : nullptr,
      out.map_elites_state ? &*out.map_elites_state : nullptr, emitters ? &*emitters : nullptr));
  if (stored != computed) {
    r.fail("corrupt archive: content checksum " + computed + " does not match the stored checksum " + stored);
  }
  return out;
}

}  // namespace

bool ArchiveMetadata::has_number(const std::string& key) const {
  auto it = extra.find(key);
  return it != extra.end() && std::holds_alternative<double>(it->second);
}

double ArchiveMetadata::number(const std::string& key) const {
  auto it = extra.find(key);
  if (it == extra.end()) throw InvalidArgument("archive metadata: no extra value '" + key + "'");
  if (!std::holds_alternative<double>(it->second)) {
    throw InvalidArgument("archive metadata: extra value '" + key + "' is not a number");
  }
  return std::get<double>(it->second);
}

void save_archive(const std::string& path, const Archive& archive, const ArchiveMetadata& metadata) {
  save_atomic(path, archive, metadata, nullptr, nullptr, nullptr);
}

void save_checkpoint(const std::string& path, const MapElites& me, ArchiveMetadata metadata) {
  const MapElitesState state = me.state();
  metadata.evaluations = state.evaluations;
  metadata.invalid_evaluations = state.invalid_evaluations;
  if (!me.config().has_emitters()) {
    save_atomic(path, me.archive(), metadata, &me.config(), &state, nullptr);
    return;
  }
  const EmittersPart emitters{YAML::Dump(emitters_yaml_node(me.config())), me.emitter_state()};
  save_atomic(path, me.archive(), metadata, &me.config(), &state, &emitters);
}

ArchiveFile load_archive(const std::string& path) {
  H5::Exception::dontPrint();
  if (!io::file_exists(path)) throw IoError(path + ": no such file");
  const Reader r(path);
  htri_t is_hdf5 = -1;
  try {
    is_hdf5 = H5::H5File::isHdf5(path);
  } catch (const H5::Exception&) {
  }
  if (is_hdf5 <= 0) r.fail("not an HDF5 file (foreign, truncated or corrupt); expected a safe-ite map");
  try {
    H5::H5File file(path, H5F_ACC_RDONLY);
    return read_file(r, file);
  } catch (const H5::Exception& e) {
    r.fail("corrupt or truncated archive (HDF5: " + e.getFuncName() + ": " + e.getDetailMsg() + ")");
  }
}

MapElites resume_map_elites(ArchiveFile file) {
  if (!file.map_elites_state || !file.map_elites_config) {
    throw IoError("resume: the file is a plain archive without MAP-Elites state (not a checkpoint)");
  }
  MapElites me(*file.map_elites_config, std::move(file.archive), Rng(file.metadata.seed));
  me.restore(*file.map_elites_state);
  if (file.map_elites_config->has_emitters() && !file.emitter_state)
    throw IoError("resume: the checkpoint's config has emitters but the file holds no emitter state");
  if (file.emitter_state) {
    try {
      me.restore_emitters(*file.emitter_state);
    } catch (const InvalidArgument& e) {
      throw IoError(std::string("resume: ") + e.what());
    }
  }
  return me;
}

}  // namespace safeite::qd
