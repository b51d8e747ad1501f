// phplan._phplan: the compiled half of the Python module `phplan` (phplan/__init__.py takes
// dicts and paths and re-exports this). It binds the public C++ surface (docs/library.md) and
// nothing else: scenarios and reports cross as JSON text, read by the same readers as the CLI,
// so errors are the CLI's InputError messages. Planning, verification and the certificates run
// with the GIL released, so Python threads can plan in parallel.
#include <phplan/certificates.h>
#include <phplan/ed269_zones.h>
#include <phplan/hermite.h>
#include <phplan/measures.h>
#include <phplan/plan.h>
#include <phplan/report.h>
#include <phplan/scenario.h>
#include <phplan/spatial_certificates.h>
#include <phplan/spatial_chain.h>
#include <phplan/spatial_hermite.h>
#include <phplan/trajectory.h>
#include <phplan/verify.h>
#include <phplan/version.h>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>

namespace py = pybind11;
using namespace phplan;

namespace {

using Curve = PHQuintic<double>;
using PyComplex = std::complex<double>;

// phplan.InputError (a ValueError): created once, lives as long as the process.
PyObject* input_error_type = nullptr;

Complex<double> from_py(PyComplex z) { return {z.real(), z.imag()}; }
PyComplex to_py(const Complex<double>& z) { return {z.re, z.im}; }

// JSON text as Python objects (dicts keep the writer's key order; "Infinity" stays a string).
py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// (n, 2) array of points.
py::array_t<double> points_array(const std::vector<Complex<double>>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t(2)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < points.size(); ++k) {
    a(k, 0) = points[k].re;
    a(k, 1) = points[k].im;
  }
  return out;
}

using SpatialCurve = SpatialPHQuintic<double>;
using Triple = std::array<double, 3>;
using Quad = std::array<double, 4>;  // [a, ax, ay, az], report.md's order

Triple to_py(const Vec3<double>& v) { return {v.x, v.y, v.z}; }
Quad to_py(const Quaternion<double>& q) { return {q.a, q.x, q.y, q.z}; }
Quaternion<double> quaternion_from_py(const Quad& q) { return {q[0], q[1], q[2], q[3]}; }

// (n, 3) array of points.
py::array_t<double> points_array(const std::vector<Vec3<double>>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t(3)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < points.size(); ++k) {
    a(k, 0) = points[k].x;
    a(k, 1) = points[k].y;
    a(k, 2) = points[k].z;
  }
  return out;
}

// f(t) for each t of a float or an array of them: (3,) or (..., 3).
template <class F>
py::array_t<double> vectors_at(const py::array_t<double, py::array::forcecast>& t, F f) {
  std::vector<py::ssize_t> shape(t.shape(), t.shape() + t.ndim());
  shape.push_back(3);
  py::array_t<double> out(shape);
  const double* in = t.data();
  double* o = out.mutable_data();
  for (py::ssize_t k = 0; k < t.size(); ++k) {
    const Vec3<double> v = f(in[k]);
    o[3 * k] = v.x;
    o[3 * k + 1] = v.y;
    o[3 * k + 2] = v.z;
  }
  return out;
}

// The trajectory CSV's columns as named arrays.
template <class Row>
py::dict columns_of(const std::vector<Row>& rows, std::initializer_list<std::pair<const char*, double Row::*>> fields) {
  py::dict columns;
  for (const auto& [name, field] : fields) {
    py::array_t<double> a(static_cast<py::ssize_t>(rows.size()));
    auto v = a.mutable_unchecked<1>();
    for (std::size_t k = 0; k < rows.size(); ++k) v(k) = rows[k].*field;
    columns[name] = a;
  }
  return columns;
}

py::dict trajectory_columns(const Curve& curve, double speed, double dt) {
  std::vector<TrajectoryRow> rows;
  {
    py::gil_scoped_release release;
    rows = trajectory_rows(std::span(&curve, 1), speed, dt);
  }
  using R = TrajectoryRow;
  return columns_of<R>(rows, {{"time", &R::time}, {"s", &R::s}, {"x", &R::x}, {"y", &R::y}, {"heading_deg", &R::heading_deg},
                              {"curvature", &R::curvature}});
}

py::dict spatial_trajectory_columns(const SpatialCurve& curve, double speed, double dt) {
  std::vector<SpatialTrajectoryRow> rows;
  {
    py::gil_scoped_release release;
    rows = spatial_trajectory_rows(std::span(&curve, 1), speed, dt);
  }
  using R = SpatialTrajectoryRow;
  return columns_of<R>(rows, {{"time", &R::time}, {"s", &R::s}, {"x", &R::x}, {"y", &R::y}, {"z", &R::z},
                              {"heading_deg", &R::heading_deg}, {"climb_deg", &R::climb_deg}, {"curvature", &R::curvature}});
}

std::string curve_repr(const Curve& c) {
  std::ostringstream s;
  s.precision(17);
  const auto z = [&](const Complex<double>& v) { s << "(" << v.re << (std::signbit(v.im) ? "" : "+") << v.im << "j)"; };
  s << "PHQuintic(start=";
  z(c.start());
  for (int k = 0; k < 3; ++k) {
    s << ", w" << k << "=";
    z(c.preimage()[k]);
  }
  s << ")";
  return s.str();
}

// The fields every certificate has; the caller adds its own.
template <class Certificate>
py::class_<Certificate> bind_certificate(py::module_& m, const char* name) {
  return py::class_<Certificate>(m, name)
      .def_readonly("certified", &Certificate::certified)
      .def_readonly("lower", &Certificate::lower)
      .def_readonly("upper", &Certificate::upper)
      .def_readonly("nodes", &Certificate::nodes)
      .def("__repr__", [name](const Certificate& c) {
        std::ostringstream s;
        s.precision(17);
        s << name << "(certified=" << (c.certified ? "True" : "False") << ", lower=" << c.lower
          << ", upper=" << c.upper << ")";
        return s.str();
      });
}

}  // namespace

PYBIND11_MODULE(_phplan, m) {
  m.doc() = "phplan's compiled core; use the package `phplan`.";
  m.attr("__version__") = PHPLAN_VERSION;

  input_error_type = PyErr_NewExceptionWithDoc(
      "phplan.InputError",
      "Bad input (scenario, report, zones or an option): the message names the JSON path, as the CLI's.\n"
      "Attributes: json_path, detail, file (empty when not known).",
      PyExc_ValueError, nullptr);
  m.attr("InputError") = py::handle(input_error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(input_error_type)(e.with_file());
      error.attr("json_path") = e.json_path();
      error.attr("detail") = e.detail();
      error.attr("file") = e.file();
      PyErr_SetObject(input_error_type, error.ptr());
    }
  });

  py::class_<ZoneList>(m, "Zones", "Restricted zones, validated as a scenario's `zones` array.")
      .def_static("from_json", [](const std::string& text, const std::string& source) {
        return load_json_text(text, source, parse_zones);
      }, py::arg("text"), py::arg("source") = "(zones)")
      .def_readonly("ids", &ZoneList::ids)
      .def("__len__", [](const ZoneList& z) { return z.zones.size(); });

  py::class_<Scenario>(m, "Scenario", "A validated scenario (../shared/spec/scenario.md).")
      .def_static("load", [](const std::string& path, bool accept_unsafe_ends) {
        return load_scenario(path, accept_unsafe_ends ? UnsafeEnds::accept : UnsafeEnds::reject);
      }, py::arg("path"), py::arg("accept_unsafe_ends") = false,
        "Reads and validates a scenario file (accept_unsafe_ends: a start or goal within its safety margin of a zone "
        "is kept for verification, not an InputError).")
      .def_static("from_json", [](const std::string& text, const std::string& source, bool accept_unsafe_ends) {
        const UnsafeEnds ends = accept_unsafe_ends ? UnsafeEnds::accept : UnsafeEnds::reject;
        return load_json_text(text, source, [ends](const nlohmann::json& doc) { return parse_scenario(doc, ends); });
      }, py::arg("text"), py::arg("source") = "(scenario)", py::arg("accept_unsafe_ends") = false)
      .def_readonly("name", &Scenario::name)
      .def_readonly("separation", &Scenario::separation)
      .def_readonly("warnings", &Scenario::warnings)
      .def_readonly("zone_ids", &Scenario::zone_ids)
      .def_property_readonly("uav_ids", [](const Scenario& s) {
        std::vector<std::string> ids;
        for (const UavSpec& u : s.uavs) ids.push_back(u.id);
        return ids;
      })
      .def_property_readonly("zones", [](const Scenario& s) { return ZoneList{s.zones, s.zone_ids, s.zone_altitudes}; })
      .def_property_readonly("speeds", [](const Scenario& s) {
        std::vector<double> v;
        for (const UavSpec& u : s.uavs) v.push_back(u.speed);
        return v;
      }, "Per UAV, its speed (1 unless the scenario gives one).")
      .def_property_readonly("arrival_offsets", [](const Scenario& s) {
        std::vector<double> v;
        for (const UavSpec& u : s.uavs) v.push_back(u.arrival_offset);
        return v;
      })
      .def_property_readonly("has_arrival_schedule", &Scenario::has_arrival_schedule,
                             "Any speed or arrival_offset given: the report carries arrival_time and speeds.");

  m.def("read_text_file", &read_text_file, py::arg("path"), "A file's text; InputError naming it when unreadable.");
  m.def("default_scenario_json", [] { return std::string(default_scenario_json()); },
        "The embedded sample scenario (`phplan plan` with no scenario), as JSON text.");

  m.def("plan_json", [](const Scenario& scenario, const std::string& mode) {
    const PlanMode plan_mode = parse_plan_mode(mode, "mode");
    std::string text;
    {
      py::gil_scoped_release release;
      text = to_ordered_json(plan_scenario(scenario, {plan_mode, {}})).dump();
    }
    return json_loads(text);
  }, py::arg("scenario"), py::arg("mode") = "optimal", "Plans a scenario; the report as a dict.");

  m.def("verify_json", [](const Scenario& scenario, const std::string& report_text, const std::string& source) {
    std::string text;
    {
      py::gil_scoped_release release;
      const PlanReport report = load_json_text(report_text, source, parse_report);
      text = to_ordered_json(verify_report(scenario, report), scenario.name).dump();
    }
    return json_loads(text);
  }, py::arg("scenario"), py::arg("report_text"), py::arg("source") = "(report)",
        "Re-checks a report (JSON text) against a scenario; `phplan verify --json`'s object as a dict.");

  m.def("ed269_zones_json", [](const std::string& text, const std::string& source, double latitude, double longitude,
                               double altitude) {
    const ZoneImportOrigin origin{latitude, longitude, altitude};
    const ZoneImport import = load_json_text(text, source, [&](const nlohmann::json& doc) { return import_ed269_zones(doc, origin); });
    return py::make_tuple(json_loads(scenario_zones_json(import.zones).dump()), import.warnings);
  }, py::arg("text"), py::arg("source"), py::arg("latitude"), py::arg("longitude"), py::arg("altitude") = 0.0,
        "ED-269 zones (JSON text): (`phplan zones`' {\"zones\": [...]} dict, warnings); ValueError for an origin out of range.");

  py::class_<Curve>(m, "PHQuintic",
                    "A planar PH quintic, exactly its start point and preimage w0, w1, w2 (r' = w^2).")
      .def(py::init([](PyComplex start, PyComplex w0, PyComplex w1, PyComplex w2) {
        return Curve(from_py(start), from_py(w0), from_py(w1), from_py(w2));
      }), py::arg("start"), py::arg("w0"), py::arg("w1"), py::arg("w2"))
      .def_property_readonly("start", [](const Curve& c) { return to_py(c.start()); })
      .def_property_readonly("preimage", [](const Curve& c) {
        return py::make_tuple(to_py(c.preimage()[0]), to_py(c.preimage()[1]), to_py(c.preimage()[2]));
      })
      .def_property_readonly("control_points", [](const Curve& c) {
        const auto p = c.control_points();
        return points_array(std::vector<Complex<double>>(p.begin(), p.end()));
      }, "The Bezier control points p0..p5 as a (6, 2) array.")
      .def_property_readonly("length", &exact_arc_length, "The exact arc length, rounded to nearest.")
      .def("point", py::vectorize([](const Curve* c, double t) { return to_py(c->point(t)); }),
           py::arg("t"), "r(t) as a complex number (an array of them for an array of t).")
      .def("curvature", py::vectorize([](const Curve* c, double t) { return c->curvature(t); }), py::arg("t"),
           "Signed curvature at t (positive turning left).")
      .def("speed", py::vectorize([](const Curve* c, double t) { return c->speed(t); }), py::arg("t"),
           "Parametric speed sigma(t) = |w(t)|^2.")
      .def("sample", [](const Curve& c, int n) {
        if (n < 2) throw py::value_error("sample: n must be at least 2");
        std::vector<Complex<double>> points;
        for (int k = 0; k < n; ++k) points.push_back(c.point(k == n - 1 ? 1.0 : double(k) / (n - 1)));
        return points_array(points);
      }, py::arg("n"), "r(t) at n equally spaced t in [0, 1] (both ends included): an (n, 2) array.")
      .def("trajectory", &trajectory_columns, py::arg("speed") = 1.0, py::arg("dt") = 0.1,
           "The trajectory CSV's columns (time, s, x, y, heading_deg, curvature) as arrays.")
      .def("__repr__", &curve_repr);

  constexpr double kDegrees = 180 / std::numbers::pi;
  py::class_<SpatialCurve>(m, "SpatialPHQuintic",
                           "A spatial PH quintic, exactly its start point (x, y, z) and quaternion preimage A0, A1, A2, "
                           "each (a, ax, ay, az) (r' = A i A*; report.md, \"Spatial paths\").")
      .def(py::init([](Triple start, Quad a0, Quad a1, Quad a2) {
        return SpatialCurve({start[0], start[1], start[2]}, quaternion_from_py(a0), quaternion_from_py(a1),
                            quaternion_from_py(a2));
      }), py::arg("start"), py::arg("A0"), py::arg("A1"), py::arg("A2"))
      .def_static("lifted", [](const Curve& planar, double z0, double climb_deg) {
        return lifted_helix(planar, z0, climb_deg / kDegrees);
      }, py::arg("planar"), py::arg("z0"), py::arg("climb_deg"),
                  "The planar curve lifted at a constant flight-path angle from height z0 (still PH).")
      .def_property_readonly("start", [](const SpatialCurve& c) { return to_py(c.start()); })
      .def_property_readonly("preimage", [](const SpatialCurve& c) {
        return py::make_tuple(to_py(c.preimage()[0]), to_py(c.preimage()[1]), to_py(c.preimage()[2]));
      })
      .def_property_readonly("control_points", [](const SpatialCurve& c) {
        const auto p = c.control_points();
        return points_array(std::vector<Vec3<double>>(p.begin(), p.end()));
      }, "The Bezier control points p0..p5 as a (6, 3) array.")
      .def_property_readonly("length", [](const SpatialCurve& c) { return round_to_nearest(c.convert<Rational>().arc_length()); },
                             "The exact 3D arc length, rounded to nearest.")
      .def("point", [](const SpatialCurve& c, const py::array_t<double, py::array::forcecast>& t) {
        return vectors_at(t, [&](double u) { return c.point(u); });
      }, py::arg("t"), "r(t): a (3,) array, or (n, 3) for n values of t.")
      .def("tangent", [](const SpatialCurve& c, const py::array_t<double, py::array::forcecast>& t) {
        return vectors_at(t, [&](double u) { return c.unit_tangent(u); });
      }, py::arg("t"), "The unit tangent r'/|r'| at t: (3,) or (n, 3).")
      .def("curvature", py::vectorize([](const SpatialCurve* c, double t) { return curvature(*c, t); }), py::arg("t"),
           "The unsigned 3D curvature |r' x r''| / |r'|^3 at t.")
      .def("climb", py::vectorize([](const SpatialCurve* c, double t) { return climb_angle(*c, t) * kDegrees; }),
           py::arg("t"), "The flight-path angle asin(z'/|r'|) at t, in degrees (positive climbing).")
      .def("speed", py::vectorize([](const SpatialCurve* c, double t) { return c->speed(t); }), py::arg("t"),
           "Parametric speed sigma(t) = |A(t)|^2.")
      .def("sample", [](const SpatialCurve& c, int n) {
        if (n < 2) throw py::value_error("sample: n must be at least 2");
        std::vector<Vec3<double>> points;
        for (int k = 0; k < n; ++k) points.push_back(c.point(k == n - 1 ? 1.0 : double(k) / (n - 1)));
        return points_array(points);
      }, py::arg("n"), "r(t) at n equally spaced t in [0, 1] (both ends included): an (n, 3) array.")
      .def("trajectory", &spatial_trajectory_columns, py::arg("speed") = 1.0, py::arg("dt") = 0.1,
           "The spatial trajectory CSV's columns (time, s, x, y, z, heading_deg, climb_deg, curvature) as arrays.")
      .def("__repr__", [](const SpatialCurve& c) {
        std::ostringstream s;
        s.precision(17);
        const auto list = [&](const auto& v) {
          s << "(";
          for (std::size_t k = 0; k < v.size(); ++k) s << (k ? ", " : "") << v[k];
          s << ")";
        };
        s << "SpatialPHQuintic(start=";
        list(to_py(c.start()));
        for (int k = 0; k < 3; ++k) {
          s << ", A" << k << "=";
          list(to_py(c.preimage()[k]));
        }
        s << ")";
        return s.str();
      });

  py::class_<HermiteBranches>(m, "HermiteBranches", "The four PH quintics for Hermite data.")
      .def_property_readonly("curves", [](const HermiteBranches& b) {
        return std::vector<Curve>(b.curves.begin(), b.curves.end());
      })
      .def_readonly("bending_energy", &HermiteBranches::bending_energy)
      .def_readonly("chosen", &HermiteBranches::chosen, "The branch of least bending energy.");
  m.def("hermite", [](PyComplex p0, PyComplex p5, PyComplex d0, PyComplex d5) {
    return hermite_branches({from_py(p0), from_py(p5), from_py(d0), from_py(d5)});
  }, py::arg("p0"), py::arg("p5"), py::arg("d0"), py::arg("d5"),
        "The four PH quintics from p0 to p5 with r'(0) = d0, r'(1) = d5.");
  m.def("hermite_from_poses", [](std::array<double, 3> from, std::array<double, 3> to, double c0, double c5) {
    const double deg = std::numbers::pi / 180;
    return hermite_branches(pose_hermite({from[0], from[1], from[2] * deg}, {to[0], to[1], to[2] * deg}, c0, c5));
  }, py::arg("start"), py::arg("goal"), py::arg("c0"), py::arg("c5"),
        "The four PH quintics between poses (x, y, heading_deg) with end speeds c0 = |r'(0)|, c5 = |r'(1)|.");

  bind_certificate<CurvatureCertificate>(m, "CurvatureCertificate")
      .def_readonly("limit", &CurvatureCertificate::limit)
      .def_readonly("witness_t", &CurvatureCertificate::witness_t)
      .def_readonly("witness_t_exact", &CurvatureCertificate::witness_exact)
      .def_readonly("cusp", &CurvatureCertificate::cusp)
      .def_readonly("exact_fallback", &CurvatureCertificate::exact_fallback);
  bind_certificate<ClearanceCertificate>(m, "ClearanceCertificate")
      .def_readonly("required", &ClearanceCertificate::required)
      .def_readonly("nearest_zone", &ClearanceCertificate::nearest_zone, "index into the zones; -1: none")
      .def_readonly("witness_t", &ClearanceCertificate::witness_t)
      .def_readonly("witness_t_exact", &ClearanceCertificate::witness_exact)
      .def_readonly("exact_fallback", &ClearanceCertificate::exact_fallback);
  bind_certificate<SeparationCertificate>(m, "SeparationCertificate")
      .def_readonly("required", &SeparationCertificate::required)
      .def_readonly("witness_time", &SeparationCertificate::witness_time, "time of the proven violation")
      .def_readonly("witness_s", &SeparationCertificate::witness_s, "a's arc length at the proven violation")
      .def_readonly("exact_fallback", &SeparationCertificate::exact_fallback);

  bind_certificate<ClimbCertificate>(m, "ClimbCertificate")
      .def_readonly("lowest", &ClimbCertificate::lowest, "lower <= min gamma <= lowest (degrees)")
      .def_readonly("highest", &ClimbCertificate::highest, "highest <= max gamma <= upper (degrees)")
      .def_readonly("max_descent_deg", &ClimbCertificate::max_descent_deg)
      .def_readonly("max_climb_deg", &ClimbCertificate::max_climb_deg)
      .def_readonly("witness_t", &ClimbCertificate::witness_t)
      .def_readonly("witness_t_exact", &ClimbCertificate::witness_exact)
      .def_readonly("cusp", &ClimbCertificate::cusp)
      .def_readonly("exact_fallback", &ClimbCertificate::exact_fallback);

  const auto released = py::call_guard<py::gil_scoped_release>();
  m.def("certify_spatial_curvature", &certify_spatial_curvature, py::arg("curve"), py::arg("kappa_max"),
        py::arg("tolerance") = 1e-9, released, "Proves max kappa <= kappa_max (3D) or refutes it; encloses max kappa.");
  m.def("certify_climb", &certify_climb, py::arg("curve"), py::arg("max_descent_deg"), py::arg("max_climb_deg"),
        py::arg("tolerance") = 1e-9, released,
        "Proves -max_descent_deg <= gamma(t) <= max_climb_deg for every t or refutes it; encloses the range of gamma.");
  m.def("certify_curvature", &certify_curvature, py::arg("curve"), py::arg("kappa_max"), py::arg("tolerance") = 1e-9,
        released, "Proves max |kappa| <= kappa_max or refutes it; encloses max |kappa|.");
  m.def("certify_clearance", [](const Curve& curve, const ZoneList& zones, double required, double tolerance) {
    return certify_clearance(curve, zones.zones, required, tolerance);
  }, py::arg("curve"), py::arg("zones"), py::arg("required"), py::arg("tolerance") = 1e-9, released,
        "Proves min signed distance to the zones >= required or refutes it; encloses the minimum.");
  m.def("certify_separation", [](const Curve& a, const Curve& b, double required, double tolerance, double speed_a, double speed_b) {
    return certify_separation(a, b, required, tolerance, SeparationSpeeds{speed_a, speed_b});
  }, py::arg("a"), py::arg("b"), py::arg("required"), py::arg("tolerance") = 1e-9, py::arg("speed_a") = 1.0,
        py::arg("speed_b") = 1.0, released,
        "Two UAVs leaving together at constant speeds: proves their distance stays >= required while both fly, or refutes it.");
}
