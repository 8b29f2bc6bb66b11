// JUnit XML as Ant's schema (JUnit.xsd) asks: every required element and attribute.
#include "LabBatchReport.h"

#include "LabMarkup.h"

#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <sstream>

namespace lablight
{
std::string junitReport(const BatchOutcome& outcome)
{
  size_t failures = 0;
  size_t errors = 0;
  for (const CaseResult& result : outcome.results)
  {
    failures += result.status == "fail";
    errors += !passed(result) && result.status != "fail";
  }
  char host[256] = "localhost";
  gethostname(host, sizeof host - 1);
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  const std::string suite = std::filesystem::path(outcome.manifest.path).stem().string();
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"lablight\" tests=\"" << outcome.results.size() << "\" failures=\"" << failures
      << "\" errors=\"" << errors << "\" time=\"" << outcome.seconds << "\">\n"
      << "  <testsuite package=\"lablight\" id=\"0\" name=\"" << escapeMarkup(suite) << "\" timestamp=\"" << stamp
      << "\" hostname=\"" << escapeMarkup(host) << "\" tests=\"" << outcome.results.size() << "\" failures=\""
      << failures << "\" errors=\"" << errors << "\" skipped=\"0\" time=\"" << outcome.seconds << "\">\n"
      << "    <properties>\n      <property name=\"manifest\" value=\"" << escapeMarkup(outcome.manifest.path)
      << "\"/>\n    </properties>\n";
  for (size_t i = 0; i < outcome.results.size(); ++i)
  {
    const CaseResult& result = outcome.results[i];
    xml << "    <testcase name=\"" << escapeMarkup(outcome.manifest.cases[i].name) << "\" classname=\"lablight."
        << escapeMarkup(suite) << "\" time=\"" << result.seconds << "\"";
    if (passed(result))
    {
      xml << "/>\n";
      continue;
    }
    const char* element = result.status == "fail" ? "failure" : "error";
    xml << ">\n      <" << element << " message=\"" << escapeMarkup(result.error) << "\" type=\"" << result.status
        << "\">" << escapeMarkup(result.error) << "</" << element << ">\n    </testcase>\n";
  }
  xml << "    <system-out/>\n    <system-err/>\n  </testsuite>\n</testsuites>\n";
  return xml.str();
}
}
