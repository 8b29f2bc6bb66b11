// index.html: one page, no scripts or outside files but the case images in the report folder.
#include "LabBatchReport.h"

#include "LabMarkup.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace lablight
{
namespace
{
int rank(const std::string& status)
{
  const char* order[] = { "crash", "timeout", "error", "fail" };
  for (int i = 0; i < 4; ++i)
  {
    if (status == order[i])
    {
      return i;
    }
  }
  return 4;
}

std::string number(const std::optional<double>& value)
{
  if (!value)
  {
    return "";
  }
  std::ostringstream text;
  text << *value;
  return text.str();
}

void figure(std::ostringstream& html, const char* caption, const std::string& image)
{
  html << "<figure><figcaption>" << caption << "</figcaption>";
  if (image.empty())
  {
    html << "<div class=\"none\">none</div>";
  }
  else
  {
    html << "<a href=\"" << escapeMarkup(image) << "\"><img src=\"" << escapeMarkup(image) << "\" alt=\"" << caption
         << "\"></a>";
  }
  html << "</figure>";
}

const char* style =
  "body{font-family:sans-serif;margin:1.5em;background:#f6f6f6}"
  "table{border-collapse:collapse}td,th{padding:2px 10px;border-bottom:1px solid #ccc;text-align:left}"
  "section{background:#fff;margin:1em 0;padding:0.5em 1em;border-left:6px solid #2a2}"
  "section.failed{border-color:#d22}figure{display:inline-block;margin:0 1em 0 0}"
  "img{max-width:400px;image-rendering:pixelated}.none{width:200px;padding:2em;color:#888}"
  ".status{font-weight:bold;text-transform:uppercase}";
}

std::vector<size_t> failuresFirst(const std::vector<CaseResult>& results)
{
  std::vector<size_t> order(results.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::stable_sort(
    order.begin(), order.end(), [&](size_t a, size_t b) { return rank(results[a].status) < rank(results[b].status); });
  return order;
}

std::string htmlReport(const BatchOutcome& outcome)
{
  std::map<std::string, int> counts;
  for (const CaseResult& result : outcome.results)
  {
    ++counts[result.status];
  }
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>lablight batch: "
       << escapeMarkup(outcome.manifest.path) << "</title><style>" << style << "</style></head><body>\n"
       << "<h1>lablight batch</h1>\n<p>" << escapeMarkup(outcome.manifest.path) << ": " << outcome.results.size()
       << " cases in " << outcome.seconds << " s";
  for (const auto& [status, count] : counts)
  {
    html << ", " << count << " " << status;
  }
  html << "</p>\n<table><tr><th>case</th><th>status</th><th>metric</th><th>score</th><th>threshold</th>"
       << "<th>time (s)</th><th>backend</th><th>error</th></tr>\n";
  const std::vector<size_t> order = failuresFirst(outcome.results);
  for (size_t i : order)
  {
    const CaseResult& result = outcome.results[i];
    const std::string name = escapeMarkup(outcome.manifest.cases[i].name);
    html << "<tr><td><a href=\"#" << name << "\">" << name << "</a></td><td class=\"status\">" << result.status
         << "</td><td>" << outcome.manifest.cases[i].metric << "</td><td>" << number(result.score) << "</td><td>"
         << number(result.threshold) << "</td><td>" << result.seconds << "</td><td>" << escapeMarkup(result.backend)
         << "</td><td>" << escapeMarkup(result.error) << "</td></tr>\n";
  }
  html << "</table>\n";
  for (size_t i : order)
  {
    const CaseResult& result = outcome.results[i];
    const std::string name = escapeMarkup(outcome.manifest.cases[i].name);
    html << "<section id=\"" << name << "\" class=\"" << (passed(result) ? "passed" : "failed") << "\"><h2>" << name
         << " <span class=\"status\">" << result.status << "</span></h2>";
    if (!result.error.empty())
    {
      html << "<p>" << escapeMarkup(result.error) << "</p>";
    }
    figure(html, "baseline", result.baseline);
    figure(html, "render", result.render);
    figure(html, "difference", result.difference);
    html << "</section>\n";
  }
  html << "</body></html>\n";
  return html.str();
}
}
