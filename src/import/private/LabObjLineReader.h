// The words of one OBJ line, read in place: numbers and corners without copies.
#ifndef LabObjLineReader_h
#define LabObjLineReader_h

#include <charconv>
#include <limits>
#include <string_view>

namespace lablight::obj
{
inline bool isBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

inline std::string_view trimmed(std::string_view text)
{
  while (!text.empty() && isBlank(text.front()))
  {
    text.remove_prefix(1);
  }
  while (!text.empty() && isBlank(text.back()))
  {
    text.remove_suffix(1);
  }
  return text;
}

/// Reads the words of one line; numbers are parsed in place, without copies.
class LineReader
{
public:
  static constexpr long absent = std::numeric_limits<long>::min();

  LineReader(const char* begin, const char* end)
    : At(begin)
    , End(end)
  {
  }

  bool atEnd()
  {
    this->skipBlanks();
    return this->At == this->End;
  }

  std::string_view word()
  {
    this->skipBlanks();
    const char* start = this->At;
    while (this->At != this->End && !isBlank(*this->At))
    {
      ++this->At;
    }
    return { start, static_cast<size_t>(this->At - start) };
  }

  std::string_view rest() { return trimmed({ this->At, static_cast<size_t>(this->End - this->At) }); }

  /// A whole word that is a number; false (and the word kept in `bad`) otherwise.
  bool number(float& value, std::string_view& bad)
  {
    const std::string_view text = this->word();
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+' && last - first > 1 && first[1] != '-')
    {
      ++first; // from_chars takes no '+'
    }
    const auto [end, status] = std::from_chars(first, last, value);
    if (status != std::errc() || end != last || text.empty())
    {
      bad = text;
      return false;
    }
    return true;
  }

  /// One corner `v`, `v/vt`, `v//vn` or `v/vt/vn`; raw 1-based or negative indices,
  /// `absent` where not given. False when the word is not of that form.
  bool corner(long& v, long& vt, long& vn, std::string_view& text)
  {
    text = this->word();
    const char* p = text.data();
    const char* last = p + text.size();
    vt = vn = absent;
    if (!integer(p, last, v))
    {
      return false;
    }
    if (p != last && *p == '/')
    {
      ++p;
      if (p != last && *p != '/' && !integer(p, last, vt))
      {
        return false;
      }
      if (p != last && *p == '/')
      {
        ++p;
        if (!integer(p, last, vn))
        {
          return false;
        }
      }
    }
    return p == last;
  }

private:
  /// A decimal integer with an optional sign (hand-written: from_chars was a tenth of
  /// the import).
  static bool integer(const char*& p, const char* last, long& value)
  {
    const bool negative = p != last && *p == '-';
    const char* digit = p + (negative || (p != last && *p == '+'));
    long magnitude = 0;
    const char* first = digit;
    for (; digit != last && *digit >= '0' && *digit <= '9' && digit - first < 18; ++digit)
    {
      magnitude = magnitude * 10 + (*digit - '0');
    }
    if (digit == first || (digit != last && *digit >= '0' && *digit <= '9'))
    {
      return false; // no digits, or too many
    }
    value = negative ? -magnitude : magnitude;
    p = digit;
    return true;
  }

  void skipBlanks()
  {
    while (this->At != this->End && isBlank(*this->At))
    {
      ++this->At;
    }
  }

  const char* At;
  const char* End;
};
}

#endif
