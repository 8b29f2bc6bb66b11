// The OBJ parse cut into pieces at chosen places (a line end right at the cut, a usemtl,
// o, g or s line on it, CRLF text) gives what one piece gives, value for value.
#include "LabObjCount.h"
#include "LabObjParse.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

using namespace lablight::obj;

// Field by field, for the comparisons below (the parser itself never compares them).
namespace lablight::obj
{
bool operator==(const Corner& a, const Corner& b)
{
  return std::tie(a.position, a.texcoord, a.normal) == std::tie(b.position, b.texcoord, b.normal);
}
bool operator==(const Run& a, const Run& b)
{
  return std::tie(a.firstElement, a.material, a.smoothing, a.part) ==
    std::tie(b.firstElement, b.material, b.smoothing, b.part);
}
bool operator==(const Part& a, const Part& b)
{
  return std::tie(a.object, a.group) == std::tie(b.object, b.group);
}
bool operator==(const Mtllib& a, const Mtllib& b)
{
  return std::tie(a.name, a.line) == std::tie(b.name, b.line);
}
}

namespace
{
struct Parsed
{
  ObjData data;
  Diagnostics report;
};

/// With `read`, through copies `window` bytes at a time, as of a mapped file.
Parsed parse(const std::string& text, size_t pieces, const TextReader& read = {}, size_t window = copyWindow)
{
  Parsed parsed;
  parsed.report.setFile("cut.obj");
  ParseOptions options;
  options.pieces = pieces;
  options.read = read;
  options.window = window;
  parsed.data = parseObj(text, parsed.report, options);
  return parsed;
}

/// A reader of `text` whose reads copy nothing from byte `failAt` on.
TextReader readFailingAt(const std::string& text, size_t failAt)
{
  return [&text, failAt](const char* at, size_t bytes, char* into)
  {
    const size_t offset = static_cast<size_t>(at - text.data());
    const size_t copied = offset >= failAt ? 0 : std::min(bytes, failAt - offset);
    std::memcpy(into, at, copied);
    return copied;
  };
}

/// `text` padded with a comment so that a cut into 2 pieces starts looking for a line end
/// at byte `at` of the original text (moved by the padding, when it goes in front).
std::string cutAt(std::string text, size_t at)
{
  const auto padding = [](size_t length)
  { return length < 2 ? std::string(length, '\n') : "#" + std::string(length - 2, 'x') + "\n"; };
  if (text.size() < 2 * at)
  {
    return text + padding(2 * at - text.size());
  }
  return padding(text.size() - 2 * at) + text;
}

std::string firstPiece(const std::string& text)
{
  return std::string(cutIntoPieces(text, 2).at(0));
}

/// The material name and part of element e.
std::string materialOf(const ObjData& data, size_t e)
{
  std::int32_t material = 0;
  for (const Run& run : data.runs)
  {
    material = run.firstElement <= e ? run.material : material;
  }
  return data.materialNames.at(static_cast<size_t>(material));
}

const Part& partOf(const ObjData& data, size_t e)
{
  std::int32_t part = 0;
  for (const Run& run : data.runs)
  {
    part = run.firstElement <= e ? run.part : part;
  }
  return data.parts.at(static_cast<size_t>(part));
}

template <typename A, typename B>
void expectSameArray(const A& a, const B& b, const char* what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i)
  {
    ASSERT_TRUE(a[i] == b[i]) << what << "[" << i << "]";
  }
}

void expectSame(const Parsed& one, const Parsed& many, size_t pieces)
{
  SCOPED_TRACE(std::to_string(pieces) + " pieces");
  const ObjData& a = one.data;
  const ObjData& b = many.data;
#define LAB_SAME(name) expectSameArray(a.name, b.name, #name)
  LAB_SAME(positions), LAB_SAME(colours), LAB_SAME(texcoords), LAB_SAME(normals), LAB_SAME(badPositions);
  LAB_SAME(corners), LAB_SAME(elementEnd), LAB_SAME(elementKind), LAB_SAME(runs);
  LAB_SAME(materialNames), LAB_SAME(materialLines), LAB_SAME(parts), LAB_SAME(mtllibs);
#undef LAB_SAME
  EXPECT_EQ(a.skippedElements, b.skippedElements);
  EXPECT_EQ(one.report.errorLine(), many.report.errorLine());
  EXPECT_EQ(one.report.warnings(), many.report.warnings());
  EXPECT_EQ(one.report.details(), many.report.details());
}

/// Parsed in 1 and 2 pieces: the same, and the first piece ends with `firstEnds`.
Parsed parseCut(const std::string& text, const std::string& firstEnds)
{
  const std::string first = firstPiece(text);
  EXPECT_GE(first.size(), firstEnds.size());
  EXPECT_EQ(first.substr(first.size() - std::min(first.size(), firstEnds.size())), firstEnds)
    << "the cut is not where the test wants it";
  EXPECT_LT(first.size(), text.size()) << "the second piece is empty";
  Parsed one = parse(text, 1);
  expectSame(one, parse(text, 2), 2);
  return one;
}

const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
}

TEST(ObjPieces, ALineEndRightAtTheCut)
{
  const std::string body = quad + "f 1 2 3\nf 1 3 4\n";
  const std::string text = cutAt(body, body.find("f 1 2 3\n") + 7); // the '\n' of "f 1 2 3"
  const Parsed got = parseCut(text, "f 1 2 3\n");
  ASSERT_EQ(got.data.elementEnd.size(), 2u);
  EXPECT_EQ(got.data.corners[5].position, 3); // "f 1 3 4": 0-based 0, 2, 3
  EXPECT_EQ(got.data.elementEnd[1], 6u);
}

TEST(ObjPieces, ACutJustAfterALineEnd)
{
  const std::string body = quad + "f 1 2 3\nf 1 3 4\n";
  const std::string text = cutAt(body, body.find("f 1 3 4"));
  const Parsed got = parseCut(text, "f 1 3 4\n");
  EXPECT_EQ(got.data.elementEnd.size(), 2u);
}

TEST(ObjPieces, UsemtlOnTheCut)
{
  const std::string body = quad + "usemtl a\nf 1 2 3\nusemtl b\nf 1 3 4\nusemtl a\nf 2 3 4\n";
  const size_t line = body.find("usemtl b");
  for (const size_t at : { line - 1, line + 3, line + 8 }) // the line before ends, its middle, its end
  {
    const std::string text = cutAt(body, at);
    const Parsed got = parseCut(text, at < line ? "f 1 2 3\n" : "usemtl b\n");
    ASSERT_EQ(got.data.elementEnd.size(), 3u);
    EXPECT_EQ(materialOf(got.data, 0), "a");
    EXPECT_EQ(materialOf(got.data, 1), "b");
    EXPECT_EQ(materialOf(got.data, 2), "a");
    EXPECT_EQ(got.data.materialNames, (std::vector<std::string>{ "", "a", "b" }));
  }
}

TEST(ObjPieces, ObjectAndGroupLinesOnTheCut)
{
  const std::string body = quad + "o house\ng wall\nf 1 2 3\ng roof\nf 1 3 4\no shed\nf 2 3 4\n";
  for (const char* line : { "g wall", "g roof", "o shed" })
  {
    SCOPED_TRACE(line);
    const std::string text = cutAt(body, body.find(line) + 2);
    const Parsed got = parseCut(text, std::string(line) + "\n");
    ASSERT_EQ(got.data.elementEnd.size(), 3u);
    EXPECT_EQ(partOf(got.data, 0).object, "house");
    EXPECT_EQ(partOf(got.data, 0).group, "wall");
    EXPECT_EQ(partOf(got.data, 1).group, "roof");
    EXPECT_EQ(partOf(got.data, 2).object, "shed");
    EXPECT_EQ(partOf(got.data, 2).group, "roof");
  }
}

TEST(ObjPieces, SmoothingLineOnTheCut)
{
  const std::string body = quad + "s 4\nf 1 2 3\ns off\nf 1 3 4\n";
  const std::string text = cutAt(body, body.find("s off") + 1);
  const Parsed got = parseCut(text, "s off\n");
  ASSERT_EQ(got.data.runs.size(), 2u);
  EXPECT_EQ(got.data.runs[0].smoothing, 4u);
  EXPECT_EQ(got.data.runs[1].smoothing, 0u);
}

TEST(ObjPieces, CrlfTextCutAtItsCarriageReturn)
{
  const std::string body = "v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nusemtl b\r\ng wall\r\nf 1 2 3\r\nf -1 -2 -3\r\n";
  for (const char* line : { "usemtl b\r", "g wall\r", "f 1 2 3\r" })
  {
    SCOPED_TRACE(line);
    const std::string text = cutAt(body, body.find(line) + std::string(line).size() - 1); // at the '\r'
    const Parsed got = parseCut(text, std::string(line) + "\n");
    EXPECT_TRUE(got.report.warnings().empty()) << got.report.warnings().front();
    ASSERT_EQ(got.data.elementEnd.size(), 2u);
    EXPECT_EQ(materialOf(got.data, 1), "b");
    EXPECT_EQ(partOf(got.data, 1).group, "wall");
    EXPECT_EQ(got.data.corners[3].position, 2);
  }
}

// A `\` line continuation is not OBJ that this importer reads: the backslash is a bad
// corner and the next line an unknown keyword, the same however the text is cut.
TEST(ObjPieces, BackslashAtALineEndIsNotAContinuation)
{
  const std::string body = quad + "f 1 2 \\\n3 4\nf 1 2 3\n";
  const std::string text = cutAt(body, body.find("\\\n") + 1);
  const Parsed got = parseCut(text, "\\\n");
  EXPECT_EQ(got.data.elementEnd.size(), 1u);
  ASSERT_EQ(got.report.warnings().size(), 1u);
  EXPECT_NE(got.report.warnings()[0].find("got '\\'; element skipped"), std::string::npos);
}

namespace
{
/// A file with a bit of everything: colours, an unusable vertex, materials, parts,
/// smoothing groups, faces, lines and points, negative and out-of-range indices.
std::string everything()
{
  std::string text = "# a file with a bit of everything\nmtllib m.mtl\n";
  for (int i = 0; i < 40; ++i)
  {
    const int k = 4 * i + 1;
    text += "v " + std::to_string(i) + " 0 0" + (i % 3 == 0 ? " 1 0 0\n" : "\n");
    text += i == 17 ? "v 1 nan 0\n" : "v " + std::to_string(i) + " 1 0\n";
    text += "v " + std::to_string(i) + " 1 1\nv " + std::to_string(i) + " 0 1\n";
    text += "vt 0.5 0.25\nvn 0 0 1\n";
    text += i % 5 == 0 ? "usemtl m" + std::to_string(i % 3) + "\n" : "";
    text += i % 7 == 0 ? "o object" + std::to_string(i) + "\ng group " + std::to_string(i % 2) + "\n" : "";
    text += i % 4 == 0 ? "s " + std::to_string(i % 3) + "\n" : "";
    text += "f " + std::to_string(k) + "/" + std::to_string(i + 1) + " " + std::to_string(k + 1) + "/-1 " +
      std::to_string(k + 2) + "/" + std::to_string(i + 1) + " " + std::to_string(k + 3) + "/-1\n";
    text += "f -1//-1 -2//-1 -3//-1\nl " + std::to_string(k) + " " + std::to_string(k + 2) + "\np -4\n";
    text += i % 11 == 0 ? "f 1 2 999\nunknown key\n" : "";
  }
  return text;
}
}

TEST(ObjPieces, OneTwoAndSevenPiecesGiveTheSameData)
{
  const std::string text = everything();
  const Parsed one = parse(text, 1);
  EXPECT_EQ(one.data.numberOfPositions(), 160u);
  EXPECT_EQ(one.data.skippedElements, 4u + 2u); // 999 four times; vertex 70 (bad) in two faces
  EXPECT_EQ(one.data.materialNames, (std::vector<std::string>{ "", "m0", "m2", "m1" }));
  EXPECT_EQ(one.data.parts.size(), 13u); // none, then (object, "") and (object, group) six times
  EXPECT_EQ(one.data.colours.size(), 3 * 160u);
  EXPECT_EQ(one.data.colours[3 * 4], 1.0f); // vertex 5: not coloured, white
  EXPECT_EQ(one.data.colours[3 * 12 + 1], 0.0f);
  ASSERT_EQ(one.report.warnings().size(), 7u);
  EXPECT_EQ(one.report.details().size(), 4u);
  for (const size_t pieces : { 2u, 7u })
  {
    expectSame(one, parse(text, pieces), pieces);
  }
}

// Files that large (8 GB and more) are not written by a test: their counts are checked.
TEST(ObjLimits, CountsBeyondWhatTheArraysIndexAreRefused)
{
  EXPECT_EQ(beyondLimits(Counts()), "");
  Counts counts;
  counts.positions = 2147483647;
  counts.corners = 715827882;
  EXPECT_EQ(beyondLimits(counts), "");
  counts.positions = 2147483648;
  EXPECT_EQ(beyondLimits(counts), "2147483648 vertices are more than one import holds (2147483647)");
  counts.positions = 0;
  counts.corners = 715827883;
  EXPECT_EQ(beyondLimits(counts), "715827883 element corners are more than one import holds (715827882)");
}

// Found by fuzzing: a state said again (usemtl a ... usemtl a) was a second run in one
// piece, but none across a cut.
TEST(ObjPieces, AStateSaidAgainIsNoNewRunOnEitherSideOfACut)
{
  const std::string body = quad + "usemtl a\nf 1 2 3\nusemtl a\nf 1 3 4\ns 0\ng\nf 2 3 4\n";
  for (const char* line : { "usemtl a\nf 1 3", "s 0", "g\n" })
  {
    SCOPED_TRACE(line);
    const Parsed got = parseCut(cutAt(body, body.find(line) + 1),
      std::string(line).substr(0, 2) == "us"     ? "usemtl a\n"
        : std::string(line).substr(0, 2) == "s " ? "s 0\n"
                                                 : "g\n");
    ASSERT_EQ(got.data.runs.size(), 1u);
    EXPECT_EQ(materialOf(got.data, 2), "a");
  }
}

// The count looks for NUL bytes a stretch (64 KiB) at a time, not line by line: the first
// one is still named by its line, wherever it lies (the first line, a line across a stretch's
// end, the last line) and however the text is cut.
TEST(ObjPieces, ANulByteIsNamedByItsLineWhereverItLies)
{
  const std::string line = "v 0.125 0.25 0.5\n"; // 17 bytes: lines cross 64 KiB marks
  const size_t lines = 20000;
  std::string clean;
  for (size_t i = 0; i < lines; ++i)
  {
    clean += line;
  }
  for (const size_t at : { size_t(0), size_t(65535), size_t(65536), size_t(65540), size_t(200000), clean.size() - 2 })
  {
    std::string text = clean;
    text[at] = '\0';
    text[at + 300 < text.size() ? at + 300 : at] = '\0'; // a second one later on: the first is named
    const std::string expected =
      "cut.obj: line " + std::to_string(at / line.size() + 1) + ": binary data (a NUL byte); not an OBJ text file";
    for (const size_t pieces : { 1, 2, 7 })
    {
      SCOPED_TRACE("NUL at " + std::to_string(at) + ", " + std::to_string(pieces) + " pieces");
      EXPECT_EQ(parse(text, pieces).report.errorLine(), expected);
    }
  }
  EXPECT_EQ(parse(clean, 2).report.errorLine(), "");
}

// The parse reads a mapped file's text through copies as the count does: windows of any
// size, lines longer than a window and reads that fail part way parse what the text parses.
TEST(ObjPieces, ParsingCopiesInWindowsParsesWhatTheTextParses)
{
  const std::string text = everything() + "f 1 2 3 " + std::string(300, '4') + "\n# the end, no line end";
  const Parsed one = parse(text, 1);
  for (const size_t window : { size_t(1), size_t(7), size_t(64), size_t(1000), text.size() + 1 })
  {
    for (const size_t failAt : { size_t(0), size_t(7), text.size() / 2, text.size() })
    {
      SCOPED_TRACE("window " + std::to_string(window) + ", reads fail from byte " + std::to_string(failAt));
      for (const size_t pieces : { 1u, 2u })
      {
        expectSame(one, parse(text, pieces, readFailingAt(text, failAt), window), pieces);
      }
    }
  }
}

// The count reads a mapped file's text through copies, a window at a time: windows of any
// size, lines longer than a window, a NUL byte and names on a window's edge, and reads
// that fail part way, count what the text itself counts.
TEST(ObjPieces, CountingCopiesInWindowsCountsWhatTheTextCounts)
{
  std::string text = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\nusemtl wood\n"
                     "o crate\ng lid\ns 1\nf 1/1/1 2/1/1 3/1/1\nf 1 2 3 " +
    std::string(300, '1') + "\nl 1 2\n# the end, no line end";
  const auto sameCount = [](const PieceCount& got, const PieceCount& want)
  {
    const auto name = [](const std::optional<std::string_view>& v) { return v ? "'" + std::string(*v) + "'" : "none"; };
    return std::tie(got.counts.positions, got.counts.texcoords, got.counts.normals, got.counts.elements,
             got.counts.corners, got.counts.lines, got.nulLine) ==
      std::tie(want.counts.positions, want.counts.texcoords, want.counts.normals, want.counts.elements,
        want.counts.corners, want.counts.lines, want.nulLine) &&
      name(got.state.material) == name(want.state.material) && name(got.state.object) == name(want.state.object) &&
      name(got.state.group) == name(want.state.group) && name(got.state.smoothing) == name(want.state.smoothing);
  };
  for (const bool withNul : { false, true })
  {
    std::string piece = text;
    if (withNul)
    {
      piece[piece.find("v 1 1")] = '\0';
    }
    const PieceCount want = count(piece, nullptr);
    ASSERT_EQ(want.nulLine, withNul ? 4 : 0);
    for (size_t window = 1; window <= piece.size() + 1; ++window)
    {
      for (const size_t failAt : { size_t(0), size_t(7), piece.size() })
      {
        SCOPED_TRACE("window " + std::to_string(window) + ", reads fail from byte " + std::to_string(failAt));
        const PieceCount got = count(piece, nullptr, readFailingAt(piece, failAt), window);
        ASSERT_TRUE(sameCount(got, want));
        if (got.state.material)
        {
          EXPECT_EQ(got.state.material->data(), piece.data() + piece.find("wood")); // a name in the text, not the copy
        }
      }
    }
  }
}
