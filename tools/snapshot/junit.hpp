#pragma once
// JUnit XML, the report CI systems read (GitLab, Jenkins, GitHub's test
// reporters): one testsuite, one testcase per checked frame.

#include <string>
#include <vector>

namespace swish::snapshot {

struct CaseResult {
  std::string name;  // "frame 15"
  bool passed = false;
  std::string message;  // one line: why it failed (or how it passed)
  std::string details;  // more lines, for the failure's body
  double seconds = 0.0;
};

// The XML text: <testsuites><testsuite name=SUITE ...><testcase
// classname=SUITE name=...> with a <failure message=...> for each failed case.
std::string junit_xml(const std::string& suite, const std::vector<CaseResult>& cases, double seconds);

// Characters escaped for XML text and attributes (& < > " ' and control
// characters other than tab and newline dropped).
std::string xml_escape(const std::string& s);

}  // namespace swish::snapshot
