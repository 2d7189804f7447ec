#include "aar/plots.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "aar/output_dir.hpp"
#include "aar/run_table.hpp"
#include "aar/timeseries.hpp"

namespace aar {
namespace fs = std::filesystem;

std::vector<PlotSpec> standard_plots() {
  return {
      {"position_rel_contact.png",
       "UARRSI relative to the nominal contact point (tanker axes)",
       "m",
       {"dp_TB_uarrsi_x_m", "dp_TB_uarrsi_y_m", "dp_TB_uarrsi_z_m"}},
      {"boom_angles.png", "Boom angles from nominal", "rad", {"boom_theta_rad", "boom_psi_rad"}},
      {"boom_extension.png", "Boom retraction from full extension", "m", {"boom_x_m"}},
      {"boom_forces.png",
       "Boom force on the ownship (OB)",
       "N",
       {"F_OB_boom_x_N", "F_OB_boom_y_N", "F_OB_boom_z_N", "F_OB_shadow_x_N", "F_OB_shadow_y_N",
        "F_OB_shadow_z_N"}},
      {"boom_moments.png",
       "Boom moment on the ownship about the CG (OB)",
       "N m",
       {"M_OB_boom_x_Nm", "M_OB_boom_y_Nm", "M_OB_boom_z_Nm", "M_OB_shadow_x_Nm",
        "M_OB_shadow_y_Nm", "M_OB_shadow_z_Nm"}},
      {"ramp.png", "Latch ramps", "-", {"F_rmp", "M_rmp"}},
      {"throttle.png", "Throttle (pilot activity)", "-", {"throttle"}},
      {"thrust.png", "Total thrust", "N", {"thrust_N"}},
      {"attitude.png", "Attitude", "rad", {"phi_rad", "theta_rad", "psi_rad"}},
      {"rates.png", "Body rates", "rad/s", {"p_radps", "q_radps", "r_radps"}},
      {"airdata.png", "Angle of attack and sideslip", "rad", {"alpha_rad", "beta_rad"}},
      {"latch_state.png",
       "Latch state (0 free, 1 contact, 2 latched, 3 disconnect)",
       "-",
       {"state_code"}},
      {"altitude.png", "Position in W", "m", {"p_W_x_m", "p_W_y_m", "p_W_z_m"}},
  };
}

namespace {

// A binary time history as CSV text for gnuplot (numbers in their shortest exact form, text cells
// as they were recorded), written to `file`.
void write_history_csv(const RunTable& t, const fs::path& file) {
  std::string out;
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    out += (c ? "," : "") + t.names[c];
  }
  out += '\n';
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (std::size_t c = 0; c < t.names.size(); ++c) {
      if (c) out += ',';
      const auto text = t.text.find(static_cast<int>(c));
      out += text != t.text.end() ? text->second[r] : format_double(t.rows[r][c]);
    }
    out += '\n';
  }
  write_text_file(file, out);
}

}  // namespace

std::vector<fs::path> write_plots(const fs::path& run_dir) {
  fs::path csv = run_dir / "timeseries.csv";
  // A binary time history (simulation.output_format: binary): plotted from a CSV copy.
  fs::path history_copy;
  if (!fs::exists(csv) && fs::exists(run_dir / "timeseries.json")) {
    const RunTable t = read_run_table(run_dir);
    fs::create_directories(run_dir / "plots");
    history_copy = run_dir / "plots" / ".history.csv";
    write_history_csv(t, history_copy);
    csv = history_copy;
  }
  std::ifstream in(csv);
  if (!in) {
    throw std::runtime_error("cannot read " + csv.string() + " (is " + run_dir.string() +
                             " a run folder?)");
  }
  std::string header;
  std::getline(in, header);
  std::map<std::string, int> index;  // 1-based gnuplot column numbers
  {
    std::stringstream hs(header);
    int i = 1;
    for (std::string name; std::getline(hs, name, ',');) {
      index[name] = i++;
    }
  }
  if (!index.count("t_s")) {
    throw std::runtime_error(csv.string() + " has no t_s column");
  }
  // The latch state is text; gnuplot gets a numeric copy of it.
  fs::path data = csv;
  const fs::path plot_dir = run_dir / "plots";
  fs::create_directories(plot_dir);
  if (index.count("state")) {
    const int state_col = index["state"] - 1;
    data = plot_dir / ".plotdata.csv";
    std::ofstream out(data);
    out << header << ",state_code\n";
    const std::map<std::string, int> codes{
        {"free", 0}, {"contact", 1}, {"latched", 2}, {"disconnect", 3}};
    for (std::string line; std::getline(in, line);) {
      std::stringstream ls(line);
      std::string cell;
      int code = -1;
      for (int c = 0; std::getline(ls, cell, ','); ++c) {
        if (c == state_col && codes.count(cell)) {
          code = codes.at(cell);
        }
      }
      out << line << "," << code << "\n";
    }
    index["state_code"] = static_cast<int>(index.size()) + 1;  // the appended last column
  }
  std::ostringstream script;
  script << "set datafile separator ','\nset terminal pngcairo size 1000,600 noenhanced\nset grid\n"
            "set key outside right\nset xlabel 't [s]'\n";
  std::vector<fs::path> written;
  for (const PlotSpec& p : standard_plots()) {
    std::vector<std::string> present;
    for (const auto& c : p.columns) {
      if (index.count(c)) {
        present.push_back(c);
      }
    }
    if (present.empty()) {
      continue;
    }
    const fs::path png = plot_dir / p.file;
    script << "set output '" << png.string() << "'\nset title '" << p.title << "'\nset ylabel '"
           << p.y_label << "'\nplot ";
    for (std::size_t i = 0; i < present.size(); ++i) {
      script << (i ? ", " : "") << "'" << data.string() << "' using " << index["t_s"] << ":"
             << index[present[i]] << " skip 1 with lines title '" << present[i] << "'";
    }
    script << "\n";
    written.push_back(png);
  }
  const fs::path script_file = plot_dir / ".plots.gp";
  write_text_file(script_file, script.str());
  const std::string cmd = "gnuplot '" + script_file.string() + "' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string output;
  if (pipe) {
    char buf[512];
    while (fgets(buf, sizeof buf, pipe)) {
      output += buf;
    }
  }
  const int status = pipe ? pclose(pipe) : -1;
  std::error_code ec;
  fs::remove(script_file, ec);
  if (data != csv) {
    fs::remove(data, ec);
  }
  if (!history_copy.empty()) {
    in.close();
    fs::remove(history_copy, ec);
  }
  if (status != 0) {
    throw std::runtime_error(
        "gnuplot failed (is gnuplot installed? scripts/install-deps.sh "
        "installs it): " +
        output);
  }
  return written;
}

}  // namespace aar
