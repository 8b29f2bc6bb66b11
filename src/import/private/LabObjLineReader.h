// The words of one OBJ line, read in place: numbers and corners without copies.
#ifndef LabObjLineReader_h
#define LabObjLineReader_h

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <locale.h>
#include <string_view>

namespace lablight::obj
{
/// ' ', '\t', '\r', '\f' or '\v'; with no branch, so that loops counting words have none.
constexpr bool isBlank(char c)
{
  constexpr std::uint64_t blanks = 1ull << ' ' | 1ull << '\t' | 1ull << '\r' | 1ull << '\f' | 1ull << '\v';
  const auto byte = static_cast<unsigned char>(c);
  return (byte < 64) & static_cast<bool>(blanks >> (byte & 63) & 1);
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
  /// An index of more than 18 digits: beyond any count a file can hold.
  static constexpr long tooLarge = std::numeric_limits<long>::max();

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
    // Locals: a char may alias this->At, which was stored at every step (a quarter of
    // the f lines' parse in perf annotate).
    const char* start = this->At;
    const char* at = start;
    const char* end = this->End;
    while (at != end && !isBlank(*at))
    {
      ++at;
    }
    this->At = at;
    return { start, static_cast<size_t>(at - start) };
  }

  std::string_view rest() { return trimmed({ this->At, static_cast<size_t>(this->End - this->At) }); }

  /// A whole word that is a number; false (and the word kept in `bad`) otherwise.
  bool number(float& value, std::string_view& bad)
  {
    const std::string_view text = this->word();
    if (shortDecimal(text, value))
    {
      return true;
    }
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+' && last - first > 1 && first[1] != '-')
    {
      ++first; // from_chars takes no '+'
    }
    const auto [end, status] = std::from_chars(first, last, value);
    if (end != last || text.empty() || (status != std::errc() && !tiny(first, last, value)))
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
  /// The form exporters write ("-0.123456"): an optional '-', at most 7 digits, at most one
  /// '.', no exponent. Exact, the value from_chars gives: the digits (below 2^24) and 10^k
  /// (k <= 7) are floats exactly, so their one division rounds once, correctly.
  /// False, leaving `value`, for any other word (from_chars reads it).
  static bool shortDecimal(std::string_view text, float& value)
  {
    static constexpr float powersOfTen[] = { 1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f };
    const char* p = text.data();
    const char* last = p + text.size();
    const bool negative = p != last && *p == '-';
    p += negative;
    std::uint32_t digits = 0;
    int count = 0;
    int decimals = -1; // digits after the '.'; -1 before one
    for (; p != last; ++p)
    {
      if (*p >= '0' && *p <= '9')
      {
        digits = digits * 10 + static_cast<std::uint32_t>(*p - '0');
        decimals += decimals >= 0;
        if (++count > 7)
        {
          return false;
        }
      }
      else if (*p != '.' || decimals >= 0)
      {
        return false;
      }
      else
      {
        decimals = 0;
      }
    }
    if (count == 0)
    {
      return false;
    }
    const float magnitude = static_cast<float>(digits) / powersOfTen[decimals > 0 ? decimals : 0];
    value = negative ? -magnitude : magnitude;
    return true;
  }

  /// A number too small for a float (SketchUp writes `vt 0.5 -2.07453e-048`), which
  /// from_chars refuses: read as strtof does, 0 or the nearest denormal (in the C locale,
  /// whatever the program's). Too large stays refused.
  static bool tiny(const char* first, const char* last, float& value)
  {
    static const locale_t cLocale = newlocale(LC_ALL_MASK, "C", nullptr);
    char copy[64];
    const size_t length = static_cast<size_t>(last - first);
    if (length >= sizeof copy)
    {
      return false;
    }
    std::memcpy(copy, first, length);
    copy[length] = '\0';
    char* end = nullptr;
    value = strtof_l(copy, &end, cLocale);
    return end == copy + length && std::fabs(value) <= std::numeric_limits<float>::min();
  }

  /// A decimal integer with an optional sign (hand-written: from_chars was a tenth of
  /// the import); one of more than 18 digits is read as +-`tooLarge`.
  static bool integer(const char*& p, const char* last, long& value)
  {
    const bool negative = p != last && *p == '-';
    const char* digit = p + (negative || (p != last && *p == '+'));
    long magnitude = 0;
    const char* first = digit;
    for (; digit != last && *digit >= '0' && *digit <= '9'; ++digit)
    {
      magnitude = digit - first < 18 ? magnitude * 10 + (*digit - '0') : tooLarge;
    }
    if (digit == first)
    {
      return false;
    }
    value = negative ? -magnitude : magnitude;
    p = digit;
    return true;
  }

  void skipBlanks()
  {
    const char* at = this->At;
    const char* end = this->End;
    while (at != end && isBlank(*at))
    {
      ++at;
    }
    this->At = at;
  }

  const char* At;
  const char* End;
};
}

#endif
