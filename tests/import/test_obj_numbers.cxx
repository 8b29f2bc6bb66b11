// The numbers of v, vt and vn lines: every value read is, bit for bit, what strtof gives
// (in the C locale), on the fast path for "-d.dddddd" and on the general one; words
// refused, and nan and inf, as before the fast path.
#include "LabObjLineReader.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <locale.h>
#include <random>
#include <string>

using lablight::obj::LineReader;

namespace
{
/// The value `word` reads as, or why not.
testing::AssertionResult readsAsStrtof(const std::string& word)
{
  LineReader in(word.data(), word.data() + word.size());
  float value = 0;
  std::string_view bad;
  if (!in.number(value, bad))
  {
    return testing::AssertionFailure() << "'" << word << "' refused";
  }
  static const locale_t cLocale = newlocale(LC_ALL_MASK, "C", nullptr);
  const float expected = strtof_l(word.c_str(), nullptr, cLocale);
  std::uint32_t got = 0;
  std::uint32_t wanted = 0;
  std::memcpy(&got, &value, sizeof got);
  std::memcpy(&wanted, &expected, sizeof wanted);
  if (got != wanted)
  {
    return testing::AssertionFailure() << "'" << word << "' read as " << value << " (bits " << std::hex << got
                                       << "), strtof gives " << expected << " (bits " << wanted << ")";
  }
  return testing::AssertionSuccess();
}

bool refused(const std::string& word)
{
  LineReader in(word.data(), word.data() + word.size());
  float value = 0;
  std::string_view bad;
  return !in.number(value, bad) && bad == word;
}
}

TEST(ObjNumbers, TrickyWordsReadAsStrtofReadsThem)
{
  for (const char* word : { "0", "-0", "0.000000", "-0.000000", "0.1", "0.3", "0.7", "1.000001", "9999999",
         "-9999999", "0.9999999", ".9999999", "9999999.", ".5", "5.", "-.5", "0000000", "0000000.5",
         "0.12345678", "16777216", "16777217", "33554433", "0.100000001", "123456789012345678901234567890",
         "0.000000000000000000000000000000000000000000001", "+0.5", "+.5", "+5.", "+16777217", "1e5", "1E+2",
         "1.5e-3", "-2.5E-07", "1.e2", "3.4028235e38", "3.4028234663852886e38", "1.17549435e-38", "1.4e-45",
         "7.0e-46", "-2.07453e-048", "1e-50", "0.333333333333333314829616256247390992939472198486328125" })
  {
    EXPECT_TRUE(readsAsStrtof(word));
  }
}

TEST(ObjNumbers, ShortDecimalsReadAsStrtofReadsThem)
{
  std::mt19937 random(14);
  for (int i = 0; i < 200000; ++i)
  {
    const int digits = 1 + static_cast<int>(random() % 8); // 8: past the fast path's 7
    std::string word = random() % 2 ? "-" : "";
    const int point = static_cast<int>(random() % static_cast<unsigned>(digits + 2)) - 1; // -1: none
    for (int d = 0; d < digits; ++d)
    {
      word += point == d ? "." : "";
      word += static_cast<char>('0' + random() % 10);
    }
    word += point == digits ? "." : "";
    ASSERT_TRUE(readsAsStrtof(word));
  }
}

TEST(ObjNumbers, WordsThatAreNoNumberAreRefusedAsBefore)
{
  for (const char* word : { "-", "+", ".", "-.", "+-1", "--1", "1.2.3", "1,5", "1e", "1e+", "e5", ".e2", "0x1p3",
         "1e999", "-1e39", "abc", "1f", "1-", "5..", "nan(" })
  {
    EXPECT_TRUE(refused(word)) << word;
  }
}

TEST(ObjNumbers, NanAndInfinityAreReadAsBefore)
{
  for (const char* word : { "nan", "NaN", "-nan", "inf", "-inf", "infinity", "INF" })
  {
    LineReader in(word, word + std::strlen(word));
    float value = 0;
    std::string_view bad;
    ASSERT_TRUE(in.number(value, bad)) << word;
    const bool nan = std::tolower(word[word[0] == '-']) == 'n';
    EXPECT_EQ(std::isnan(value), nan) << word;
    EXPECT_EQ(std::isinf(value), !nan) << word;
    EXPECT_EQ(std::signbit(value), word[0] == '-') << word;
  }
}

TEST(ObjNumbers, TheWordsOfALineAreReadInTurn)
{
  const std::string line = "0.5\t-1.25  3 .5e1 7.\r";
  LineReader in(line.data(), line.data() + line.size());
  float value = 0;
  std::string_view bad;
  for (const float expected : { 0.5f, -1.25f, 3.0f, 5.0f, 7.0f })
  {
    ASSERT_TRUE(in.number(value, bad));
    EXPECT_EQ(value, expected);
  }
  EXPECT_TRUE(in.atEnd());
}
