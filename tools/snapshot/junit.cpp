#include "tools/snapshot/junit.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace swish::snapshot {

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\n' || ch == '\t') out += ch;
    }
  }
  return out;
}

std::string junit_xml(const std::string& suite, const std::vector<CaseResult>& cases, double seconds) {
  const auto failures = std::count_if(cases.begin(), cases.end(), [](const CaseResult& c) { return !c.passed; });
  std::ostringstream o;
  o << std::fixed << std::setprecision(3);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<testsuites tests=\"" << cases.size() << "\" failures=\"" << failures << "\" time=\"" << seconds << "\">\n";
  o << "  <testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << cases.size() << "\" failures=\"" << failures
    << "\" errors=\"0\" skipped=\"0\" time=\"" << seconds << "\">\n";
  for (const CaseResult& c : cases) {
    o << "    <testcase classname=\"" << xml_escape(suite) << "\" name=\"" << xml_escape(c.name) << "\" time=\""
      << c.seconds << "\"";
    if (c.passed) {
      o << ">\n      <system-out>" << xml_escape(c.message) << "</system-out>\n    </testcase>\n";
      continue;
    }
    o << ">\n      <failure message=\"" << xml_escape(c.message) << "\" type=\"snapshot\">"
      << xml_escape(c.details.empty() ? c.message : c.details) << "</failure>\n    </testcase>\n";
  }
  o << "  </testsuite>\n</testsuites>\n";
  return o.str();
}

}  // namespace swish::snapshot
