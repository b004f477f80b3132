// Fields: psfc.load_field, psfc.generate_fields and the Field class (the field as its file
// states it, with its geometry built once for rollouts).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "psfc/eval/generator.hpp"

namespace psfc::python {
namespace {

py::array_t<double> segment_array(const std::vector<eval::Segment>& segments) {
  py::array_t<double> out({static_cast<py::ssize_t>(segments.size()), py::ssize_t{4}});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const auto& s = segments[static_cast<std::size_t>(i)];
    a(i, 0) = s.a.x_m;
    a(i, 1) = s.a.y_m;
    a(i, 2) = s.b.x_m;
    a(i, 3) = s.b.y_m;
  }
  return out;
}

py::array_t<double> point_array(const std::vector<eval::Vec2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    a(i, 0) = points[static_cast<std::size_t>(i)].x_m;
    a(i, 1) = points[static_cast<std::size_t>(i)].y_m;
  }
  return out;
}

PyField make_field(eval::Field field) {
  return PyField{std::make_shared<const eval::World>(eval::make_world(std::move(field)))};
}

const eval::Field& field_of(const PyField& f) { return f.world->field; }

}  // namespace

std::shared_ptr<const eval::World> world_argument(const py::handle& field) {
  if (py::isinstance<PyField>(field)) return field.cast<const PyField&>().world;
  if (py::isinstance<py::str>(field) || py::hasattr(field, "__fspath__")) {
    const auto path = field.cast<std::filesystem::path>();
    return std::make_shared<const eval::World>(eval::load_world(path));
  }
  throw py::type_error("expected a psfc.Field or the path of a field file");
}

void bind_fields(py::module_& m) {
  py::class_<PyField>(m, "Field", "A field (SPEC §3): its walls, obstacles, start and targets, ready for rollouts")
      .def_property_readonly("name", [](const PyField& f) { return field_of(f).name; })
      .def_property_readonly("description", [](const PyField& f) { return field_of(f).description; })
      .def_property_readonly("file", [](const PyField& f) { return field_of(f).file; },
                             "where it was read from (\"\" when generated)")
      .def_property_readonly("size", [](const PyField& f) { return py::make_tuple(field_of(f).width_m, field_of(f).height_m); },
                             "(width, height) [m]")
      .def_property_readonly("start",
                             [](const PyField& f) {
                               const auto& s = field_of(f).start;
                               return py::make_tuple(s.x_m, s.y_m, s.heading_rad);
                             },
                             "(x, y, heading) [m, m, rad]")
      .def_property_readonly("targets", [](const PyField& f) { return point_array(field_of(f).targets); },
                             "M x 2 array of the targets (x, y) [m], visited in order")
      .def_property_readonly("segments", [](const PyField& f) { return segment_array(f.world->geometry->segments); },
                             "N x 4 array (x1, y1, x2, y2) [m] of every segment the robot sees: the 4 outer "
                             "walls, the walls, then the obstacles' edges")
      .def_property_readonly("walls", [](const PyField& f) { return segment_array(field_of(f).walls); },
                             "K x 4 array of the free walls as the file lists them [m]")
      .def_property_readonly("obstacles",
                             [](const PyField& f) {
                               py::list out;
                               for (const auto& p : field_of(f).obstacles) out.append(point_array(p));
                               return out;
                             },
                             "list of P x 2 arrays, one closed polygon each [m]")
      .def_property_readonly("time_limit_s", [](const PyField& f) { return field_of(f).time_limit_s; })
      .def_property_readonly("situations", [](const PyField& f) { return field_of(f).situations; })
      .def("to_json", [](const PyField& f) { return from_json_value(eval::to_json(field_of(f))); },
           "the field file's content as a dict")
      .def("__repr__", [](const PyField& f) {
        const auto& d = field_of(f);
        return "<psfc.Field " + d.name + ": " + std::to_string(f.world->geometry->segments.size()) + " segments, " +
               std::to_string(d.targets.size()) + " targets>";
      });

  m.def(
      "load_field",
      [](const std::filesystem::path& path) {
        eval::Field field = eval::load_field(path);
        return make_field(std::move(field));
      },
      py::arg("path"), "Reads and checks a field file (ValueError naming the file and JSON path)");
  m.def(
      "generate_fields",
      [](const std::string& family, std::size_t count, std::uint64_t seed, std::size_t first,
         const py::kwargs& options) {
        nlohmann::json j = to_json_value(options);
        j["family"] = family;
        const eval::GeneratorOptions o = eval::generator_options_from_json(j, "psfc.generate_fields options", "");
        std::vector<eval::Field> fields;
        {
          py::gil_scoped_release release;
          fields = eval::generate_fields(o, seed, count, first);
        }
        py::list out;
        for (auto& f : fields) out.append(make_field(std::move(f)));
        return out;
      },
      py::arg("family"), py::arg("count"), py::arg("seed"), py::arg("first") = 0,
      "generate_fields(family, count, seed, first=0, **options) -> [Field]\n\n"
      "Fields first .. first + count - 1 of the generator's set (family, seed). options: the\n"
      "generator's by their JSON names (size=[w, h], density, corridor_width_m, door_width_m,\n"
      "target_count, room_count, clearance_m).");
  m.attr("field_families") = [] {
    py::list out;
    for (const auto& n : eval::kFamilyNames) out.append(py::str(std::string(n)));
    return out;
  }();
}

}  // namespace psfc::python
