// Text put into XML and HTML reports.
#ifndef LabMarkup_h
#define LabMarkup_h

#include <string>

namespace lablight
{
/// The text with & < > " ' escaped, for an element's text or an attribute's value.
inline std::string escapeMarkup(const std::string& text)
{
  std::string escaped;
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        escaped += static_cast<unsigned char>(c) < 0x20 && c != '\t' ? '?' : c; // no control characters in XML
    }
  }
  return escaped;
}
}

#endif
