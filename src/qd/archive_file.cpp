#include "safeite/qd/archive_file.hpp"

#include <H5Cpp.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <nlohmann/json.hpp>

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
  for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(buf.data() + i * width, values[i].data(), values[i].size());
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

void write_string_list_attr(H5::H5Object& obj, const std::string& name, const std::vector<std::string>& values) {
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

// FNV-1a over the raw bytes of the elite arrays, in file order: detects corrupted data that HDF5
// (which checksums metadata but not raw data) would not.
template <class T>
std::uint64_t hash_bytes(const std::vector<T>& v, std::uint64_t h) {
  return io::fnv1a64(std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)), h);
}

struct EliteArrays {
  std::vector<std::uint64_t> cell;
  std::vector<std::int32_t> coords;
  std::vector<double> descriptor, objective, measures, solution;
  std::vector<std::uint64_t> eval_index;

  std::uint64_t checksum() const {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    h = hash_bytes(cell, h);
    h = hash_bytes(coords, h);
    h = hash_bytes(descriptor, h);
    h = hash_bytes(objective, h);
    h = hash_bytes(measures, h);
    h = hash_bytes(solution, h);
    return hash_bytes(eval_index, h);
  }
};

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

EliteArrays elite_arrays(const Archive& archive) {
  EliteArrays a;
  const std::size_t nd = archive.descriptor_dim(), nm = archive.measure_dim(), ns = archive.solution_dim();
  for (const std::size_t c : archive.filled_cells()) {
    a.cell.push_back(c);
    for (int b : archive.cell_coords(c)) a.coords.push_back(b);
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
std::uint64_t content_digest(const Archive& archive, const ArchiveMetadata& m, const MapElitesConfig* c,
                             const MapElitesState* s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  hash_string(h, to_yaml(archive.config()));
  hash_u64(h, archive.solution_dim());
  hash_u64(h, elite_arrays(archive).checksum());
  hash_string(h, m.config_yaml);
  hash_string(h, m.robot_model_hash);
  hash_u64(h, m.seed);
  hash_u64(h, m.evaluations);
  hash_u64(h, m.invalid_evaluations);
  hash_string(h, m.software_version);
  hash_string(h, m.created_utc);
  for (const auto& [key, value] : m.extra) {
    hash_string(h, key);
    if (const double* d = std::get_if<double>(&value)) {
      hash_double(h, *d);
    } else {
      hash_string(h, std::get<std::string>(value));
    }
  }
  if (s != nullptr && c != nullptr) {
    hash_string(h, s->rng_state);
    hash_u64(h, s->evaluations);
    hash_u64(h, s->invalid_evaluations);
    hash_u64(h, s->batches);
    for (const auto& [reason, count] : s->invalid_reasons) {
      hash_string(h, reason);
      hash_u64(h, count);
    }
    hash_u64(h, c->initial_batch);
    hash_u64(h, c->batch_size);
    hash_string(h, variation_kind_name(c->variation.kind));
    for (double v : {c->variation.sigma, c->variation.rate, c->variation.eta, c->variation.iso_sigma,
                     c->variation.line_sigma}) {
      hash_double(h, v);
    }
  }
  return h;
}

void write_file(const std::string& path, const Archive& archive, const ArchiveMetadata& meta_in,
                const MapElitesConfig* me_config, const MapElitesState* state) {
  H5::FileAccPropList fapl;
  // Object headers with checksums (HDF5 >= 1.8 format), readable by h5py.
  fapl.setLibverBounds(H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  H5::H5File file(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, fapl);
  ArchiveMetadata meta = meta_in;
  meta.software_version = kVersion;
  meta.created_utc = io::utc_timestamp();
  write_attr(file, "format", std::string(kArchiveFormat));
  write_attr(file, "checksum", io::hex64(content_digest(archive, meta, me_config, state)));
  write_attr(file, "format_version", static_cast<std::int32_t>(kArchiveFormatVersion), H5::PredType::NATIVE_INT32);

  const ArchiveConfig& cfg = archive.config();
  const std::size_t nd = archive.descriptor_dim(), nm = archive.measure_dim(), ns = archive.solution_dim();
  {
    H5::Group g = file.createGroup("grid");
    write_attr(g, "solution_dim", static_cast<std::uint64_t>(ns), H5::PredType::NATIVE_UINT64);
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
    write_data(g, "bins", bins, {nd}, H5::PredType::NATIVE_INT32);
    write_data(g, "lower", lower, {nd}, H5::PredType::NATIVE_DOUBLE);
    write_data(g, "upper", upper, {nd}, H5::PredType::NATIVE_DOUBLE);
    write_string_list(g, "measure_names", cfg.measure_names);
  }
  {
    const EliteArrays a = elite_arrays(archive);
    const std::size_t n = archive.size();
    H5::Group g = file.createGroup("elites");
    write_attr(g, "count", static_cast<std::uint64_t>(n), H5::PredType::NATIVE_UINT64);
    write_data(g, "cell", a.cell, {n}, H5::PredType::NATIVE_UINT64);
    write_data(g, "coords", a.coords, {n, nd}, H5::PredType::NATIVE_INT32);
    H5::DataSet ds = write_data(g, "descriptor", a.descriptor, {n, nd}, H5::PredType::NATIVE_DOUBLE);
    std::vector<std::string> names;
    for (const auto& d : cfg.dimensions) names.push_back(d.name);
    write_string_list_attr(ds, "names", names);
    write_data(g, "objective", a.objective, {n}, H5::PredType::NATIVE_DOUBLE);
    H5::DataSet ms = write_data(g, "measures", a.measures, {n, nm}, H5::PredType::NATIVE_DOUBLE);
    write_string_list_attr(ms, "names", cfg.measure_names);
    write_data(g, "solution", a.solution, {n, ns}, H5::PredType::NATIVE_DOUBLE);
    write_data(g, "eval_index", a.eval_index, {n}, H5::PredType::NATIVE_UINT64);
  }
  {
    H5::Group g = file.createGroup("metadata");
    write_attr(g, "config_yaml", meta.config_yaml);
    write_attr(g, "robot_model_hash", meta.robot_model_hash);
    write_attr(g, "seed", meta.seed, H5::PredType::NATIVE_UINT64);
    write_attr(g, "evaluations", meta.evaluations, H5::PredType::NATIVE_UINT64);
    write_attr(g, "invalid_evaluations", meta.invalid_evaluations, H5::PredType::NATIVE_UINT64);
    write_attr(g, "software_version", meta.software_version);
    write_attr(g, "created_utc", meta.created_utc);
    H5::Group extra = g.createGroup("extra");
    for (const auto& [key, value] : meta.extra) {
      if (const double* d = std::get_if<double>(&value)) {
        write_attr(extra, key, *d, H5::PredType::NATIVE_DOUBLE);
      } else {
        write_attr(extra, key, std::get<std::string>(value));
      }
    }
  }
  if (state != nullptr) {
    H5::Group g = file.createGroup("map_elites");
    write_attr(g, "rng_state", state->rng_state);
    write_attr(g, "evaluations", state->evaluations, H5::PredType::NATIVE_UINT64);
    write_attr(g, "invalid_evaluations", state->invalid_evaluations, H5::PredType::NATIVE_UINT64);
    write_attr(g, "batches", state->batches, H5::PredType::NATIVE_UINT64);
    write_attr(g, "invalid_reasons", nlohmann::json(state->invalid_reasons).dump());
    write_attr(g, "initial_batch", static_cast<std::uint64_t>(me_config->initial_batch), H5::PredType::NATIVE_UINT64);
    write_attr(g, "batch_size", static_cast<std::uint64_t>(me_config->batch_size), H5::PredType::NATIVE_UINT64);
    const VariationConfig& v = me_config->variation;
    write_attr(g, "variation_operator", std::string(variation_kind_name(v.kind)));
    write_attr(g, "sigma", v.sigma, H5::PredType::NATIVE_DOUBLE);
    write_attr(g, "rate", v.rate, H5::PredType::NATIVE_DOUBLE);
    write_attr(g, "eta", v.eta, H5::PredType::NATIVE_DOUBLE);
    write_attr(g, "iso_sigma", v.iso_sigma, H5::PredType::NATIVE_DOUBLE);
    write_attr(g, "line_sigma", v.line_sigma, H5::PredType::NATIVE_DOUBLE);
  }
  file.close();
}

void save_atomic(const std::string& path, const Archive& archive, const ArchiveMetadata& meta,
                 const MapElitesConfig* me_config, const MapElitesState* state) {
  check_extra(meta);
  H5::Exception::dontPrint();
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    write_file(tmp, archive, meta, me_config, state);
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
    if (a.getSpace().getSimpleExtentNpoints() != 1) fail("attribute '" + where + name + "' is not a single string");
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

ArchiveFile read_file(const Reader& r, const H5::H5File& file) {
  // Format and version first, so that a foreign file gets a message about what it is. The version
  // is read before the format text so that a version-1 file (variable-length strings, which this
  // reader never touches) gets a message saying how to convert it.
  if (!file.attrExists("format")) r.fail("not a safe-ite map (no 'format' attribute on '/')");
  std::int32_t version = -1;
  if (file.attrExists("format_version")) {
    version = r.number_attr<std::int32_t>(file, "/", "format_version", H5::PredType::NATIVE_INT32, H5T_INTEGER);
  }
  if (version == 1) {
    r.fail("archive format version 1 (variable-length strings) is no longer read by safe-ite " +
           std::string(kVersion) + "; convert the file with scripts/convert_archive_v1.py (docs/archive-format.md)");
  }
  if (file.openAttribute("format").getTypeClass() == H5T_STRING &&
      file.openAttribute("format").getStrType().isVariableStr()) {
    r.fail("not a safe-ite map (its 'format' attribute is variable-length text; safe-ite maps store "
           "fixed-length text)");
  }
  const std::string format = r.string_attr(file, "/", "format");
  if (format != kArchiveFormat) {
    r.fail("not a safe-ite map (format attribute is '" + format + "', expected '" + kArchiveFormat + "')");
  }
  if (version != kArchiveFormatVersion) {
    r.fail("unsupported archive format version " + std::to_string(version) + " (this build of safe-ite " +
           kVersion + " reads version " + std::to_string(kArchiveFormatVersion) + ")");
  }

  // Grid.
  H5::Group grid = r.group(file, "grid");
  if (!grid.nameExists("names")) r.fail("missing dataset '/grid/names'");
  H5::DataSpace name_space = grid.openDataSet("names").getSpace();
  if (name_space.getSimpleExtentNdims() != 1) r.fail("dataset '/grid/names' must be 1-D");
  hsize_t nd = 0;
  name_space.getSimpleExtentDims(&nd);
  if (nd == 0) r.fail("the grid has no dimension");
  ArchiveConfig cfg;
  const auto names = r.read_strings(grid, "grid", "names", nd);
  const auto bins = r.read<std::int32_t>(grid, "grid", "bins", {nd}, H5::PredType::NATIVE_INT32, H5T_INTEGER);
  const auto lower = r.read<double>(grid, "grid", "lower", {nd}, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  const auto upper = r.read<double>(grid, "grid", "upper", {nd}, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  for (hsize_t i = 0; i < nd; ++i) cfg.dimensions.push_back({names[i], bins[i], lower[i], upper[i]});
  if (!grid.nameExists("measure_names")) r.fail("missing dataset '/grid/measure_names'");
  H5::DataSpace mspace = grid.openDataSet("measure_names").getSpace();
  if (mspace.getSimpleExtentNdims() != 1) r.fail("dataset '/grid/measure_names' must be 1-D");
  hsize_t nm = 0;
  mspace.getSimpleExtentDims(&nm);
  cfg.measure_names = r.read_strings(grid, "grid", "measure_names", nm);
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
  ArchiveFile out{Archive(cfg, ns), {}, std::nullopt, std::nullopt};

  // Elites.
  H5::Group eg = r.group(file, "elites");
  const std::uint64_t n = r.u64_attr(eg, "/elites/", "count");
  if (n > num_cells) r.fail("/elites/count is " + std::to_string(n) + ", more than the " +
                            std::to_string(num_cells) + " cells");
  EliteArrays a;
  a.cell = r.read<std::uint64_t>(eg, "elites", "cell", {n}, H5::PredType::NATIVE_UINT64, H5T_INTEGER);
  a.coords = r.read<std::int32_t>(eg, "elites", "coords", {n, nd}, H5::PredType::NATIVE_INT32, H5T_INTEGER);
  a.descriptor = r.read<double>(eg, "elites", "descriptor", {n, nd}, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  a.objective = r.read<double>(eg, "elites", "objective", {n}, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  a.measures = r.read<double>(eg, "elites", "measures", {n, nm}, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  a.solution = r.read<double>(eg, "elites", "solution", {n, ns}, H5::PredType::NATIVE_DOUBLE, H5T_FLOAT);
  a.eval_index = r.read<std::uint64_t>(eg, "elites", "eval_index", {n}, H5::PredType::NATIVE_UINT64, H5T_INTEGER);
  if (!all_finite(a.descriptor) || !all_finite(a.objective) || !all_finite(a.measures) || !all_finite(a.solution)) {
    r.fail("corrupt elite data: non-finite values");
  }
  Archive& archive = out.archive;
  for (std::uint64_t i = 0; i < n; ++i) {
    Elite e;
    e.cell = a.cell[i];
    const std::string row = "elite row " + std::to_string(i) + " (cell " + std::to_string(e.cell) + ")";
    if (e.cell >= num_cells) r.fail(row + ": cell index out of range [0, " + std::to_string(num_cells) + ")");
    if (archive.occupied(e.cell)) r.fail(row + ": cell appears twice");
    const std::vector<int> coords(a.coords.begin() + i * nd, a.coords.begin() + (i + 1) * nd);
    if (coords != archive.cell_coords(e.cell)) r.fail(row + ": coords do not match the cell index");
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

  // Metadata.
  H5::Group mg = r.group(file, "metadata");
  ArchiveMetadata& m = out.metadata;
  m.config_yaml = r.string_attr(mg, "/metadata/", "config_yaml");
  m.robot_model_hash = r.string_attr(mg, "/metadata/", "robot_model_hash");
  m.seed = r.u64_attr(mg, "/metadata/", "seed");
  m.evaluations = r.u64_attr(mg, "/metadata/", "evaluations");
  m.invalid_evaluations = r.u64_attr(mg, "/metadata/", "invalid_evaluations");
  m.software_version = r.string_attr(mg, "/metadata/", "software_version");
  m.created_utc = r.string_attr(mg, "/metadata/", "created_utc");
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

  // MAP-Elites state (checkpoints).
  if (file.nameExists("map_elites")) {
    H5::Group g = file.openGroup("map_elites");
    const std::string w = "/map_elites/";
    MapElitesState s;
    s.rng_state = r.string_attr(g, w, "rng_state");
    try {
      Rng check;
      check.set_state(s.rng_state);
    } catch (const InvalidArgument& e) {
      r.fail(std::string("/map_elites/rng_state: ") + e.what());
    }
    s.evaluations = r.u64_attr(g, w, "evaluations");
    s.invalid_evaluations = r.u64_attr(g, w, "invalid_evaluations");
    s.batches = r.u64_attr(g, w, "batches");
    if (s.invalid_evaluations > s.evaluations) r.fail("/map_elites: more invalid evaluations than evaluations");
    for (const std::size_t c : archive.filled_cells()) {
      if (archive.eval_index(c) >= s.evaluations) {
        r.fail("cell " + std::to_string(c) + ": eval index " + std::to_string(archive.eval_index(c)) +
               " is not below the " + std::to_string(s.evaluations) + " evaluations done");
      }
    }
    try {
      const auto reasons = nlohmann::json::parse(r.string_attr(g, w, "invalid_reasons"));
      s.invalid_reasons = reasons.get<std::map<std::string, std::uint64_t>>();
    } catch (const nlohmann::json::exception& e) {
      r.fail(std::string("/map_elites/invalid_reasons: ") + e.what());
    }
    MapElitesConfig c;
    c.initial_batch = r.u64_attr(g, w, "initial_batch");
    c.batch_size = r.u64_attr(g, w, "batch_size");
    try {
      c.variation.kind = parse_variation_kind(r.string_attr(g, w, "variation_operator"));
    } catch (const InvalidArgument& e) {
      r.fail(std::string("/map_elites: ") + e.what());
    }
    c.variation.sigma = r.double_attr(g, w, "sigma");
    c.variation.rate = r.double_attr(g, w, "rate");
    c.variation.eta = r.double_attr(g, w, "eta");
    c.variation.iso_sigma = r.double_attr(g, w, "iso_sigma");
    c.variation.line_sigma = r.double_attr(g, w, "line_sigma");
    try {
      validate(c);
    } catch (const InvalidArgument& e) {
      r.fail(std::string("/map_elites: ") + e.what());
    }
    out.map_elites_config = c;
    out.map_elites_state = s;
  }
  const std::string stored = r.string_attr(file, "/", "checksum");
  const std::string computed =
      io::hex64(content_digest(out.archive, out.metadata, out.map_elites_config ? &*out.map_elites_config : nullptr,
                               out.map_elites_state ? &*out.map_elites_state : nullptr));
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
  save_atomic(path, archive, metadata, nullptr, nullptr);
}

void save_checkpoint(const std::string& path, const MapElites& me, ArchiveMetadata metadata) {
  const MapElitesState state = me.state();
  metadata.evaluations = state.evaluations;
  metadata.invalid_evaluations = state.invalid_evaluations;
  save_atomic(path, me.archive(), metadata, &me.config(), &state);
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
  return me;
}

}  // namespace safeite::qd
