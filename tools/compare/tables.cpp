#include "tools/compare/tables.hpp"

#include <sstream>

#include "io/text_io.hpp"
#include "tools/compare/labels.hpp"

namespace swish::cli::compare {

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string markdown_table(const std::vector<Result>& results) {
  std::string md =
      "| setting | outcome | steps | simulated s | wall s | simulation ms per simulated s | final energy J |\n"
      "| --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const Result& r : results) {
    std::string outcome = r.run.status == "ok" ? "stable" : r.run.status;
    if (!r.run.message.empty())
      outcome = r.run.message.rfind(r.run.status, 0) == 0 ? r.run.message : outcome + ": " + r.run.message;
    std::string escaped;
    for (const char c : outcome) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    md += "| " + r.label + " | " + escaped + " | " + std::to_string(r.run.steps) + " | " + fixed(r.run.simulated_s, 3) +
          " | " + fixed(r.run.wall_s, 2) + " | " + fixed(r.run.simulation_ms_per_simulated_s(), 1) + " | " +
          fixed(r.run.final_energy_j, 1) + " |\n";
  }
  return md;
}

void write_tables(const std::vector<Result>& results, const std::string& csv, const std::string& md, bool frames_kept) {
  std::string c =
      "setting,row,column,status,frames_written,steps,simulated_s,wall_s,simulation_ms_per_simulated_s,"
      "final_energy_j,message";
  c += frames_kept ? ",folder\n" : "\n";
  for (const Result& r : results) {
    std::ostringstream line;
    line.precision(10);
    line << csv_field(r.label) << ',' << r.row << ',' << r.column << ',' << r.run.status << ',' << r.run.frames_written
         << ',' << r.run.steps << ',' << r.run.simulated_s << ',' << r.run.wall_s << ','
         << r.run.simulation_ms_per_simulated_s() << ',' << r.run.final_energy_j << ',' << csv_field(r.run.message);
    if (frames_kept) line << ',' << csv_field(r.dir);
    line << '\n';
    c += line.str();
  }
  io::write_text_whole(csv, c);
  io::write_text_whole(md, markdown_table(results));
}

}  // namespace swish::cli::compare
