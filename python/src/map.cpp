// safeite.Map: a behavior-performance map file. The elites' arrays are gathered once at load in
// the map's filled order (the order of the adaptation's candidates) and handed out as read-only
// numpy views that keep the Map alive, so reading them never copies.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "from_apps.hpp"
#include "map_py.hpp"
#include "safeite/core/error.hpp"

namespace safeite::python {

PyMap::PyMap(LoadedMap loaded) : map(std::move(loaded)) {
  const qd::Archive& a = map.file->archive;
  const auto n = static_cast<Eigen::Index>(a.size());
  descriptors.resize(n, static_cast<Eigen::Index>(a.descriptor_dim()));
  measures.resize(n, static_cast<Eigen::Index>(a.measure_dim()));
  solutions.resize(n, static_cast<Eigen::Index>(a.solution_dim()));
  objectives.resize(n);
  cells.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t c = a.filled_cells()[static_cast<std::size_t>(i)];
    cells[static_cast<std::size_t>(i)] = static_cast<std::int64_t>(c);
    objectives[i] = a.objective(c);
    std::copy_n(a.descriptor_data(c), descriptors.cols(), descriptors.row(i).data());
    std::copy_n(a.measures_data(c), measures.cols(), measures.row(i).data());
    std::copy_n(a.solution_data(c), solutions.cols(), solutions.row(i).data());
  }
}

namespace {

py::dict metadata_dict(const qd::ArchiveMetadata& md) {
  py::dict d;
  d["config_yaml"] = md.config_yaml;
  d["robot_model_hash"] = md.robot_model_hash;
  d["seed"] = md.seed;
  d["evaluations"] = md.evaluations;
  d["invalid_evaluations"] = md.invalid_evaluations;
  d["software_version"] = md.software_version;
  d["created_utc"] = md.created_utc;
  for (const auto& [k, v] : md.extra) {
    if (const auto* s = std::get_if<std::string>(&v)) {
      d[py::str(k)] = *s;
    } else {
      d[py::str(k)] = std::get<double>(v);
    }
  }
  return d;
}

py::list grid_list(const qd::ArchiveConfig& c) {
  py::list l;
  for (const auto& dim : c.dimensions) {
    py::dict d;
    d["name"] = dim.name;
    if (!c.is_cvt()) d["bins"] = dim.bins;  // a CVT dimension has no bins
    d["lower"] = dim.lower;
    d["upper"] = dim.upper;
    l.append(d);
  }
  return l;
}

// A map from arrays (elites of another tool, synthetic maps for benchmarks): one elite per row,
// placed in the cell of its descriptor; two rows in one cell keep the better one (the archive's rule).
std::shared_ptr<PyMap> from_arrays(const py::list& grid, py::handle solutions, py::handle objectives,
                                   py::handle descriptors, py::handle measures,
                                   const std::vector<std::string>& measure_names,
                                   std::optional<double> threshold, const std::string& threshold_measure) {
  qd::ArchiveConfig config;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::string where = "grid[" + std::to_string(i) + "]";
    if (!py::isinstance<py::dict>(grid[i]))
      throw py::type_error(where + ": expected a dict {name, bins, lower, upper}");
    const py::dict d = grid[i].cast<py::dict>();
    for (const char* key : {"name", "bins", "lower", "upper"}) {
      if (!d.contains(key)) throw InvalidArgument(where + ": missing key '" + key + "'");
    }
    if (!py::isinstance<py::str>(d["name"])) throw py::type_error(where + ".name: expected a string");
    if (!py::isinstance<py::int_>(d["bins"]) || py::isinstance<py::bool_>(d["bins"])) {
      throw py::type_error(where + ".bins: expected an integer");
    }
    qd::GridDimension dim;
    dim.name = d["name"].cast<std::string>();
    dim.bins = d["bins"].cast<int>();
    dim.lower = number_arg(d["lower"], where + ".lower");
    dim.upper = number_arg(d["upper"], where + ".upper");
    config.dimensions.push_back(dim);
  }
  config.measure_names = measure_names;
  qd::validate(config);
  const RowMatrix x = matrix_arg(solutions, "solutions");
  const auto n = x.rows();
  const Eigen::VectorXd f = eigen_vector_arg(objectives, "objectives", n);
  const RowMatrix d =
      matrix_arg(descriptors, "descriptors", static_cast<std::ptrdiff_t>(config.descriptor_dim()));
  const RowMatrix mm = matrix_arg(measures, "measures", static_cast<std::ptrdiff_t>(config.measure_dim()));
  if (d.rows() != n || mm.rows() != n)
    throw InvalidArgument("descriptors, measures: expected one row per solution");
  if (x.cols() == 0) throw InvalidArgument("solutions: expected at least one column");
  auto file = std::make_shared<qd::ArchiveFile>(
      qd::ArchiveFile{qd::Archive(config, static_cast<std::size_t>(x.cols())), {}, {}, {}, {}});
  for (Eigen::Index i = 0; i < n; ++i) {
    file->archive.add(x.row(i).data(), f[i], d.row(i).data(), mm.row(i).data(),
                      static_cast<std::uint64_t>(i));
  }
  if (threshold) {
    if (!std::isfinite(*threshold)) throw InvalidArgument("threshold: expected a finite number");
    file->metadata.extra["safety_threshold"] = *threshold;
    file->metadata.extra["safety_threshold_measure"] = threshold_measure;
  }
  file->metadata.evaluations = static_cast<std::uint64_t>(n);
  LoadedMap loaded;
  loaded.file = file;
  loaded.threshold = threshold;
  loaded.threshold_measure = threshold_measure;
  return std::make_shared<PyMap>(std::move(loaded));
}

}  // namespace

using MapClass = py::class_<PyMap, std::shared_ptr<PyMap>>;

// Map.load and Map.from_arrays.
void def_map_loaders(MapClass& cls) {
  cls.def_static(
         "load", [](const std::string& path) { return std::make_shared<PyMap>(load_map(path)); },
         py::arg("path"),
         "Loads and validates a map file (safeite.IoError if corrupt or foreign, InvalidArgument if empty).")
      .def_static(
          "from_arrays", &from_arrays, py::arg("grid"), py::arg("solutions"), py::arg("objectives"),
          py::arg("descriptors"), py::arg("measures"), py::arg("measure_names"),
          py::arg("threshold") = py::none(), py::arg("threshold_measure") = "safety",
          "A map from arrays (one elite per row, kept if best in its cell) on a grid given as the `grid` "
          "attribute (grid maps only).\n"
          "Not backed by a file (path and hash are empty): save() it, then load() it to adapt with a trial "
          "log.");
}

// The elites as read-only numpy views that keep the Map alive.
void def_map_arrays(MapClass& cls) {
  cls.def_property_readonly(
         "descriptors",
         [](py::object self) {
           auto& s = self.cast<PyMap&>();
           return readonly_view(s.descriptors.data(), s.descriptors.rows(), s.descriptors.cols(), self);
         },
         "Each elite's descriptor, N x d (unscaled, as stored).")
      .def_property_readonly(
          "objectives",
          [](py::object self) {
            auto& s = self.cast<PyMap&>();
            return readonly_view(s.objectives.data(), s.objectives.size(), -1, self);
          },
          "Each elite's objective (speed, m/s), N values.")
      .def_property_readonly(
          "measures",
          [](py::object self) {
            auto& s = self.cast<PyMap&>();
            return readonly_view(s.measures.data(), s.measures.rows(), s.measures.cols(), self);
          },
          "Each elite's measures, N x m, columns named by measure_names.")
      .def_property_readonly(
          "solutions",
          [](py::object self) {
            auto& s = self.cast<PyMap&>();
            return readonly_view(s.solutions.data(), s.solutions.rows(), s.solutions.cols(), self);
          },
          "Each elite's controller parameters, N x p, in [0, 1].")
      .def_property_readonly(
          "cells",
          [](py::object self) {
            auto& s = self.cast<PyMap&>();
            py::array a(py::dtype::of<std::int64_t>(), {static_cast<py::ssize_t>(s.cells.size())},
                        {static_cast<py::ssize_t>(sizeof(std::int64_t))}, s.cells.data(), self);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
          },
          "Each elite's archive cell index (grid: row-major over the grid; cvt: its centroid's row), N "
          "values.");
}

// The grid, metadata, threshold and file of the map.
void def_map_attributes(MapClass& cls) {
  cls.def_property_readonly(
         "grid", [](const PyMap& s) { return grid_list(s.map.file->archive.config()); },
         "The descriptor dimensions: one dict {name, bins, lower, upper} each (no bins in a cvt map).")
      .def_property_readonly(
          "archive_type",
          [](const PyMap& s) {
            return std::string(qd::archive_type_name(s.map.file->archive.config().type));
          },
          "'grid' or 'cvt' (docs/qd.md).")
      .def_property_readonly(
          "centroids",
          [](py::object self) {
            const qd::Archive& a = self.cast<PyMap&>().map.file->archive;
            const auto rows = static_cast<std::ptrdiff_t>(a.centroids().size() / a.descriptor_dim());
            return readonly_view(a.centroids().data(), rows, static_cast<std::ptrdiff_t>(a.descriptor_dim()),
                                 self);
          },
          "A cvt map's centroids, num_cells x d (row = cell index); 0 x d for a grid map.")
      .def(
          "cell_centre",
          [](const PyMap& s, std::size_t cell) { return s.map.file->archive.cell_centre(cell); },
          py::arg("cell"), "The centre of a grid cell, or the centroid of a cvt cell (descriptor units).")
      .def_property_readonly(
          "measure_names", [](const PyMap& s) { return s.map.file->archive.config().measure_names; },
          "Names of the measures columns.")
      .def_property_readonly(
          "metadata", [](const PyMap& s) { return metadata_dict(s.map.file->metadata); },
          "The map's metadata: config_yaml, robot_model_hash, seed, evaluations, ... and extra keys.")
      .def_property_readonly(
          "threshold", [](const PyMap& s) { return s.map.threshold; },
          "The calibrated safety threshold stored in the map, or None.")
      .def_property_readonly(
          "threshold_measure", [](const PyMap& s) { return s.map.threshold_measure; },
          "The measure the threshold applies to (default 'safety').")
      .def_property_readonly(
          "path", [](const PyMap& s) { return s.map.path; }, "The file it was loaded from.")
      .def_property_readonly(
          "hash", [](const PyMap& s) { return s.map.hash; },
          "FNV-1a hash of the file's bytes (trial logs refer to it).")
      .def_property_readonly(
          "robot_path", [](const PyMap& s) { return s.map.robot_path; },
          "Robot file of the map's config (may be empty).")
      .def_property_readonly(
          "episode_duration", [](const PyMap& s) { return s.map.episode_duration; },
          "Episode length the elites were rated with (s; 0: the robot file's).")
      .def_property_readonly(
          "num_cells", [](const PyMap& s) { return s.map.file->archive.num_cells(); },
          "Number of cells of the grid (filled or not).");
}

// len(), cell_of, row_of_cell, save, repr.
void def_map_methods(MapClass& cls) {
  cls.def(
         "__len__", [](const PyMap& s) { return s.map.file->archive.size(); },
         "Number of elites (filled cells).")
      .def(
          "cell_of",
          [](const PyMap& s, py::handle descriptor) {
            const qd::Archive& a = s.map.file->archive;
            const auto d =
                vector_arg(descriptor, "descriptor", static_cast<std::ptrdiff_t>(a.descriptor_dim()));
            return a.cell_index(d);
          },
          py::arg("descriptor"),
          "The cell of a descriptor (grid: clipped into the grid; cvt: nearest centroid).")
      .def(
          "row_of_cell",
          [](const PyMap& s, std::int64_t cell) -> std::optional<Eigen::Index> {
            for (std::size_t i = 0; i < s.cells.size(); ++i)
              if (s.cells[i] == cell) return static_cast<Eigen::Index>(i);
            return std::nullopt;
          },
          py::arg("cell"), "Row of the elite in `cell` in the arrays, or None if the cell is empty.")
      .def(
          "save",
          [](const PyMap& s, const std::string& path) {
            py::gil_scoped_release release;
            qd::save_archive(path, s.map.file->archive, s.map.file->metadata);
          },
          py::arg("path"), "Writes the map (archive and metadata, no MAP-Elites state) atomically to `path`.")
      .def("__repr__", [](const PyMap& s) {
        return "<safeite.Map '" + s.map.path + "': " + std::to_string(s.map.file->archive.size()) + " of " +
               std::to_string(s.map.file->archive.num_cells()) + " cells>";
      });
}

void bind_map(py::module_& m) {
  py::class_<PyMap, std::shared_ptr<PyMap>> cls(
      m, "Map", R"(A behavior-performance map (HDF5 file of `safe-ite map build`).

Arrays are read-only numpy views in the map's filled order (row i is the adaptation's
candidate i); they keep the Map alive.)");
  def_map_loaders(cls);
  def_map_arrays(cls);
  def_map_attributes(cls);
  def_map_methods(cls);
}

}  // namespace safeite::python
