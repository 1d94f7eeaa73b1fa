#include "tools/swish/man_page.hpp"

#include <sstream>

namespace swish::cli {

namespace {

// Text as roff: backslashes escaped, hyphens as minus signs (so options
// can be searched and copied), a line that would start a request guarded.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\')
      out += "\\e";
    else if (c == '-')
      out += "\\-";
    else
      out += c;
    line_start = c == '\n';
  }
  return out;
}

void options(std::ostringstream& o, const CLI::App& cmd) {
  for (const CLI::Option* opt : cmd.get_options()) {
    if (opt->get_group().empty()) continue;                       // hidden
    if (opt->check_name("--help") && cmd.get_parent()) continue;  // said once, for swish itself
    o << ".TP\n.B " << roff(opt->get_positional() ? opt->get_name(true) : opt->get_name(false, true));
    const std::string type = opt->get_type_name();
    if (!type.empty() && opt->get_type_size() != 0) o << " \\fI" << roff(type) << "\\fR";
    o << "\n" << roff(opt->get_description());
    const std::string def = opt->get_default_str();
    if (!def.empty()) o << " (default: " << roff(def) << ")";
    o << "\n";
  }
}

}  // namespace

std::string man_page(const CLI::App& app, const std::string& version) {
  std::ostringstream o;
  o << ".TH SWISH 1 \"\" \"" << roff(version) << "\" \"User Commands\"\n"
    << ".SH NAME\nswish \\- " << roff(app.get_description().substr(app.get_description().find(": ") + 2)) << "\n"
    << ".SH SYNOPSIS\n.B swish\n\\fISUBCOMMAND\\fR \\fISCENE\\fR [\\fIOPTIONS\\fR]\n"
    << ".SH DESCRIPTION\nswish reads a scene file (TOML: a mass-spring net, the balls thrown into it, the frame,\n"
    << "the ground and the physical effects that are on), simulates it and renders it headless with\n"
    << "OpenGL to PNG frames and videos. Each subcommand below takes the scene file first.\n"
    << "The README (share/doc/swish/README.md) describes the scene keys and the physics.\n"
    << ".SH OPTIONS\n";
  options(o, app);
  o << ".SH SUBCOMMANDS\n";
  for (const CLI::App* sub : app.get_subcommands({})) {
    o << ".SS " << roff(sub->get_name()) << "\n" << roff(sub->get_description()) << "\n";
    options(o, *sub);
    // A subcommand's own footer, before the exit statuses every --help ends with.
    std::string own = sub->get_footer();
    if (const std::string all = app.get_footer(); own.size() >= all.size() && own.ends_with(all))
      own.resize(own.size() - all.size());
    while (!own.empty() && own.back() == '\n') own.pop_back();
    if (!own.empty()) o << ".PP\n" << roff(own) << "\n";
  }
  o << ".SH EXIT STATUS\n"
    << roff(app.get_footer()) << "\n"
    << ".SH ENVIRONMENT\n"
    << ".TP\n.B SWISH_DATA_DIR\nThe folder holding swish's assets/ (default: ../share/swish beside the binary).\n"
    << ".TP\n.B SWISH_OSMESA_LIBRARY\nThe OSMesa library that \\-\\-gl auto and osmesa load (default: "
       "libOSMesa.so.8).\n"
    << ".TP\n.B SWISH_MEMORY_BUDGET\nThe memory budget when \\-\\-memory\\-budget is not given (e.g. 8G).\n"
    << ".TP\n.B SWISH_UPDATE_SNAPSHOTS\nSet to 1: swish snapshot rewrites its baselines (as \\-\\-update).\n"
    << ".SH FILES\n.TP\n.I share/swish/scenes/\nThe example scenes (basket.toml is the reference).\n"
    << ".TP\n.I share/swish/assets/\nThe default meshes and textures.\n"
    << ".SH SEE ALSO\n.BR ffmpeg (1),\n.BR parallel (1),\n.BR gnuplot (1)\n";
  return o.str();
}

}  // namespace swish::cli
