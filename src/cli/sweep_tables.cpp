#include "cli/sweep_tables.hpp"

#include <fmt/core.h>

#include <fstream>

#include "cli/child_process.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"

namespace vesicle::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* error_prefix = "vesicle: error: ";

/// The last non-empty line of a run's log ("" if there is none).
std::string last_log_line(const fs::path& log) {
  std::ifstream stream(log);
  std::string line, last;
  while (std::getline(stream, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

/// A CSV line: fields with ',', '"' or a line break quoted (RFC 4180).
std::string csv_row(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(cells[i]);
  }
  line += '\n';
  return line;
}

/// A Markdown table line "| a | b |", '|' in a cell escaped.
std::string markdown_row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& cell : cells) {
    line += ' ';
    for (char c : cell) {
      if (c == '|') line += '\\';
      line += c;
    }
    line += " |";
  }
  line += '\n';
  return line;
}

/// The numbers of the table from a summary: t, steps, wall_s, E_K, E_GL, E_H, E_total.
std::vector<std::string> summary_numbers(const nlohmann::json& summary, bool full_precision) {
  std::vector<std::string> cells;
  auto add = [&](const nlohmann::json& value) {
    std::string text;
    if (value.is_number_integer()) {
      text = std::to_string(value.get<long long>());
    } else if (value.is_number()) {
      if (full_precision) {
        CsvValue(value.get<double>()).append_to(text);
      } else {
        text = fmt::format("{:.6g}", value.get<double>());
      }
    }
    cells.push_back(text);
  };
  const nlohmann::json none = nullptr;
  auto get = [&](const nlohmann::json& object, const char* key) -> const nlohmann::json& {
    return object.is_object() && object.contains(key) ? object[key] : none;
  };
  for (const char* key : {"t", "steps", "wall_s"}) add(get(summary, key));
  const nlohmann::json& energies = get(summary, "energies");
  for (const char* key : {"E_K", "E_GL", "E_H", "E_total"}) add(get(energies, key));
  return cells;
}

void write_table_files(const fs::path& output, const std::vector<GridAxis>& axes,
                       const std::vector<SweepRun>& runs, const std::vector<RunRow>& rows) {
  std::vector<std::string> header = {"run"};
  for (const GridAxis& axis : axes) header.push_back(axis.key);
  for (const char* c :
       {"stop_reason", "T", "t", "steps", "wall_s", "E_K", "E_GL", "E_H", "E_total", "message"}) {
    header.push_back(c);
  }
  auto cells = [&](std::size_t i, bool csv) {
    std::vector<std::string> c = {runs[i].name};
    c.insert(c.end(), runs[i].values.begin(), runs[i].values.end());
    c.push_back(rows[i].stop_reason);
    c.push_back(rows[i].T);
    for (std::string& n : summary_numbers(rows[i].summary, csv)) c.push_back(n);
    c.push_back(rows[i].message);
    return c;
  };

  std::string csv = csv_row(header);
  for (std::size_t i = 0; i < runs.size(); ++i) csv += csv_row(cells(i, true));
  write_file_atomically(output / "sweep.csv", csv);

  std::string md = "# vesicle sweep: " + output.string() + "\n\n" +
                   "One row per run (folder `<run>` here, its summary.json). T: the critical time "
                   "(first t with min K < K0); inf: equilibrium, or t_max reached without it; "
                   "empty: stopped before either. t: time reached; wall_s: run time in seconds; "
                   "energies at the end.\n\n" +
                   markdown_row(header) +
                   markdown_row(std::vector<std::string>(header.size(), "---"));
  for (std::size_t i = 0; i < runs.size(); ++i) md += markdown_row(cells(i, false));
  write_file_atomically(output / "sweep.md", md);
}

}  // namespace

RunRow make_row(const SweepRun& run, const std::map<std::string, int>& exit_statuses) {
  RunRow row;
  row.summary = read_run_summary(run.dir);
  if (!row.summary.is_object() || !row.summary.contains("stop_reason")) {
    row.summary = nullptr;
    const fs::path log = run.dir / "run.log";
    const std::string last = last_log_line(log);
    const auto status = exit_statuses.find(run.name);
    if (last.starts_with(error_prefix)) {
      row.stop_reason = "failure";
      row.message = last.substr(std::string_view(error_prefix).size());
    } else if (status != exit_statuses.end()) {
      row.stop_reason = "failure";
      row.message = last.empty() ? describe_exit_status(status->second) : last;
    } else if (fs::exists(log)) {
      row.stop_reason = "unfinished";
      row.message = "started (run.log), no summary.json: still running, or killed";
    } else {
      row.stop_reason = "not_run";
    }
    return row;
  }
  const nlohmann::json& s = row.summary;
  row.stop_reason = s["stop_reason"].get<std::string>();
  row.message = s.value("message", "");
  if (s.contains("T") && s["T"].is_number()) {
    std::string text;
    CsvValue(s["T"].get<double>()).append_to(text);
    row.T = text;
  } else {
    const bool to_t_max = row.stop_reason == "end_time" && s.contains("parameters") &&
                          s["parameters"].value("t_end", 1.0) == 0.0;
    if (row.stop_reason == "equilibrium" || to_t_max) row.T = "inf";
  }
  return row;
}


std::vector<RunRow> write_tables(const SweepPlan& plan,
                                 const std::map<std::string, int>& exit_statuses) {
  std::vector<RunRow> rows;
  for (const SweepRun& run : plan.runs()) rows.push_back(make_row(run, exit_statuses));
  write_table_files(plan.output(), plan.axes(), plan.runs(), rows);
  return rows;
}

}  // namespace vesicle::cli
