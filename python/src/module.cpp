// boomsim._core: boomsim in the Python process. The calls are the command line's, through the same
// library functions (load_scenario, run_scenario, run_compare, trim_report, modes_report), so that
// a run from Python and `boomsim run` give the same results and write the same files.
// docs/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Python.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aar/assets/asset_cache.hpp"
#include "aar/io/build_info.hpp"
#include "aar/io/input_error.hpp"
#include "aar/scenario/scenario.hpp"
#include "aar/sim/provenance.hpp"
#include "aar/sim/runner.hpp"
#include "aar/sim/simulation.hpp"
#include "boomsim/compare.hpp"
#include "boomsim/reports.hpp"
#include "calls.hpp"
#include "json_to_python.hpp"

namespace py = pybind11;

namespace boomsim_py {
namespace {

std::atomic<unsigned long> g_main_thread{0};

// The boom models `--boom` takes (boomsim run --help).
const std::vector<std::string> kBoomModels = {"none", "analytical", "constraint"};

void check_boom_model(const std::string& what, const std::string& model) {
  if (std::find(kBoomModels.begin(), kBoomModels.end(), model) == kBoomModels.end()) {
    throw py::value_error(what + ": found '" + model +
                          "', expected one of none, analytical, constraint");
  }
}

// The key path an InputError's message names after its location ("s.yaml:3:5: boom.K_x_N_per_m:
// found ..."), or None when the message is free text there.
py::object key_of(const aar::InputError& e) {
  const std::string message = e.what();
  std::string prefix = aar::format_location(e.where());
  prefix += ": ";
  if (message.rfind(prefix, 0) != 0) {
    return py::none();
  }
  const std::size_t start = prefix.size();
  const std::size_t colon = message.find(": ", start);
  if (colon == std::string::npos || colon == start) {
    return py::none();
  }
  const std::string key = message.substr(start, colon - start);
  const bool is_key = std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '[' ||
           c == ']' || c == '-';
  });
  return is_key ? py::object(py::str(key)) : py::object(py::none());
}

// A numpy array that owns `values` (no copy).
py::array_t<double> to_array(std::vector<double>&& values) {
  auto* owned = new std::vector<double>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size())}, {sizeof(double)},
                             owned->data(), owner);
}

// What the run's folder holds, as Python objects: {"columns": [name], "timeseries": {name:
// ndarray}, "texts": {name: [str]}, "events": [{t_s, event, cause, details}], "summary": {...}}.
py::dict record_to_python(aar::RunRecord&& record) {
  py::dict timeseries, texts;
  for (std::size_t c = 0; c < record.names.size(); ++c) {
    const auto text = record.text.find(static_cast<int>(c));
    if (text != record.text.end()) {
      texts[py::str(record.names[c])] = py::cast(text->second);
    } else {
      timeseries[py::str(record.names[c])] = to_array(std::move(record.columns[c]));
    }
  }
  py::list events;
  for (const aar::Event& e : record.events) {
    py::dict d;
    d["t_s"] = e.t_s;
    d["event"] = e.event;
    d["cause"] = e.cause;
    d["details"] = e.details;
    events.append(d);
  }
  py::dict out;
  out["columns"] = py::cast(record.names);
  out["timeseries"] = timeseries;
  out["texts"] = texts;
  out["events"] = events;
  out["summary"] = to_python(record.summary);
  return out;
}

// The resolved scenario of a scenario `boomsim run` would start. With `check` the simulation is
// built too, so that what only it checks (the boom plugin's section, its parameter changes) is
// refused here; without, only the scenario loader's checks apply (a sweep's run identities).
std::string resolve(const std::string& scenario, const std::vector<std::string>& set, bool check) {
  return call_without_gil([&](const std::atomic<bool>*) {
    const aar::ScenarioSpec spec = aar::load_scenario(scenario, set);
    if (check) {
      const aar::Simulation built(spec);
    }
    return aar::resolved_scenario_yaml(spec);
  });
}

py::dict run(const std::string& scenario, std::vector<std::string> set,
             const std::optional<std::string>& boom, const std::optional<std::string>& out,
             bool quiet) {
  if (boom) {
    check_boom_model("boom", *boom);
    set.push_back("boom.model=" + *boom);  // as `boomsim run --boom MODEL`
  }
  aar::RunRecord record = call_without_gil([&](const std::atomic<bool>* stop) {
    const aar::ScenarioSpec spec = aar::load_scenario(scenario, set);
    aar::RunOptions options;
    if (out) {
      options.out_dir = *out;
    }
    options.quiet = quiet;
    options.interrupt = stop;
    aar::RunRecord r;
    aar::run_scenario(spec, options, &r);
    return r;
  });
  return record_to_python(std::move(record));
}

py::object compare(const std::string& scenario, const std::vector<std::string>& set,
                   const std::vector<std::string>& models, const std::string& out, bool quiet) {
  if (models.size() != 2 || models[0] == models[1]) {
    throw py::value_error("models: expected two different boom models A, B");
  }
  for (const std::string& m : models) {
    check_boom_model("models", m);
  }
  const nlohmann::ordered_json j = call_without_gil([&](const std::atomic<bool>* stop) {
    aar::CompareOptions o;
    o.out_dir = out;
    o.set_overrides = set;
    o.first_model = models[0];
    o.second_model = models[1];
    o.quiet = quiet;
    o.interrupt = stop;
    return aar::run_compare(scenario, o);
  });
  return to_python(j);
}

py::object trim(const std::string& scenario, const std::vector<std::string>& set) {
  const nlohmann::ordered_json j = call_without_gil([&](const std::atomic<bool>*) {
    return boomsim::trim_report(aar::load_scenario(scenario, set));
  });
  return to_python(j);
}

py::object modes(const std::string& scenario, const std::vector<std::string>& set,
                 bool sensitivity) {
  const nlohmann::ordered_json j = call_without_gil([&](const std::atomic<bool>*) {
    return boomsim::modes_report(aar::load_scenario(scenario, set), sensitivity);
  });
  return to_python(j);
}

py::dict asset_cache_stats() {
  py::dict out;
  for (const auto& [kind, s] : aar::AssetCache::process().stats()) {
    py::dict d;
    d["loads"] = s.loads;
    d["hits"] = s.hits;
    d["entries"] = s.entries;
    out[py::str(kind)] = d;
  }
  return out;
}

}  // namespace

bool on_main_thread() {
  return PyThread_get_thread_ident() == g_main_thread.load();
}

void set_main_thread(unsigned long thread_ident) {
  g_main_thread.store(thread_ident);
}

}  // namespace boomsim_py

PYBIND11_MODULE(_core, m) {
  using namespace boomsim_py;
  m.doc() = "boomsim in the Python process: the compiled part of the boomsim package";

  // The interpreter's main thread, where Python handles signals (Ctrl-C).
  set_main_thread(
      py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>());
  // A process that imports boomsim runs many scenarios: its wake tables and meshes are read once.
  aar::AssetCache::process().set_enabled(true);

  // aar::InputError as boomsim.InputError, a ValueError with the command line's message and the
  // place it names. Kept for the life of the process (the translator may run until its end).
  static PyObject* input_error = PyErr_NewExceptionWithDoc(
      "boomsim.InputError",
      "Bad input (a scenario, an aircraft file, a wake table, a mesh, an override, an output "
      "folder): str(e) is the message `boomsim` prints, file:line:column: key: found ..., "
      "expected ...; e.file, e.line, e.column and e.key hold the place (None where unknown).",
      PyExc_ValueError, nullptr);
  if (input_error == nullptr) {
    throw py::error_already_set();
  }
  m.attr("InputError") = py::handle(input_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) {
        std::rethrow_exception(p);
      }
    } catch (const aar::InputError& e) {
      const aar::SourceLocation& w = e.where();
      py::object exc = py::handle(input_error)(py::str(e.what()));
      exc.attr("file") = w.file.empty() ? py::object(py::none()) : py::object(py::str(w.file));
      exc.attr("line") = w.line > 0 ? py::object(py::int_(w.line)) : py::object(py::none());
      exc.attr("column") = w.column > 0 ? py::object(py::int_(w.column)) : py::object(py::none());
      exc.attr("key") = key_of(e);
      PyErr_SetObject(input_error, exc.ptr());
    }
  });

  m.def(
      "build_version", [] { return std::string(aar::build_version()); },
      "boomsim's version (the CMake project version)");
  m.def(
      "build_revision", [] { return std::string(aar::build_revision()); },
      "The source revision it was built from (git describe --always --dirty)");
  m.def("resolve", &resolve, py::arg("scenario_path"), py::arg("set") = std::vector<std::string>{},
        py::arg("check") = true,
        "The resolved scenario as YAML, the text `boomsim run` writes as scenario.resolved.yaml; "
        "InputError for anything `boomsim run` refuses before it starts");
  m.def("run", &run, py::arg("scenario_path"), py::arg("set") = std::vector<std::string>{},
        py::arg("boom") = py::none(), py::arg("out") = py::none(), py::arg("quiet") = true,
        "Runs a scenario; returns {columns, timeseries, texts, events, summary} (boomsim.run wraps "
        "it)");
  m.def("compare", &compare, py::arg("scenario_path"), py::arg("set"), py::arg("models"),
        py::arg("out"), py::arg("quiet") = true,
        "Runs `boomsim compare` into the folder `out`; returns compare.json's contents");
  m.def("trim", &trim, py::arg("scenario_path"), py::arg("set") = std::vector<std::string>{},
        "What `boomsim trim --json` prints: the ownship's trim at the scenario's flight condition");
  m.def("modes", &modes, py::arg("scenario_path"), py::arg("set") = std::vector<std::string>{},
        py::arg("sensitivity") = false,
        "What `boomsim modes --json [--sensitivity]` prints: the ownship's linear modes");
  m.def("asset_cache_stats", &asset_cache_stats,
        "The asset cache's figures by kind (wake_table, mesh): loads (files read), hits, entries");
  m.def(
      "asset_cache_enable", [](bool enabled) { aar::AssetCache::process().set_enabled(enabled); },
      py::arg("enabled"),
      "Turns the asset cache on (as importing boomsim does) or off (every run reads its files, as "
      "the command line does; the entries are dropped)");
  m.def(
      "asset_cache_clear", [] { aar::AssetCache::process().clear(); },
      "Drops every cached asset: the next run reads its files again");
}
