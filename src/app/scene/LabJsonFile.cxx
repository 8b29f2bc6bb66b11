#include "LabJsonFile.h"

#include "LabError.h"
#include "LabExitCode.h"

#include <fstream>
#include <istream>
#include <vector>

namespace lablight
{
namespace
{
using json = nlohmann::json;

// nlohmann's own document builder, keeping the key path of the value being read: a number
// beyond a double's range is reported to parse_error with its position but no path.
class PathKeepingBuilder : public nlohmann::detail::json_sax_dom_parser<json>
{
  using Builder = nlohmann::detail::json_sax_dom_parser<json>;

public:
  PathKeepingBuilder(json& document, const std::string& file)
    : Builder(document, true)
    , File(file)
  {
  }

  bool null() { return this->value() && Builder::null(); }
  bool boolean(bool v) { return this->value() && Builder::boolean(v); }
  bool number_integer(json::number_integer_t v) { return this->value() && Builder::number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return this->value() && Builder::number_unsigned(v); }
  bool number_float(json::number_float_t v, const std::string& s)
  {
    return this->value() && Builder::number_float(v, s);
  }
  bool string(std::string& v) { return this->value() && Builder::string(v); }
  bool binary(json::binary_t& v) { return this->value() && Builder::binary(v); }
  bool start_object(std::size_t n) { return this->open(false) && Builder::start_object(n); }
  bool key(std::string& k)
  {
    this->Frames.back().key = k;
    return Builder::key(k);
  }
  bool end_object() { return this->close() && Builder::end_object(); }
  bool start_array(std::size_t n) { return this->open(true) && Builder::start_array(n); }
  bool end_array() { return this->close() && Builder::end_array(); }

  using Builder::parse_error;
  template <class Exception>
  bool parse_error(const nlohmann::detail::position_t& position, const std::string& token, const Exception& e)
  {
    if constexpr (std::is_same_v<Exception, json::out_of_range>) // number overflow parsing '1e999'
    {
      const std::string path = this->path();
      throw Error(exitcode::badInput,
        this->File + ": line " + std::to_string(position.lines_read + 1) + ", column " +
          std::to_string(position.chars_read_current_line) + ": " + (path.empty() ? "" : path + ": ") + token +
          " is out of range");
    }
    return Builder::parse_error(std::size_t(position), token, e);
  }

private:
  struct Frame
  {
    bool array;
    size_t count = 0; // values begun so far, in an array
    std::string key;  // the key last read, in an object
  };

  bool value()
  {
    if (!this->Frames.empty() && this->Frames.back().array)
    {
      ++this->Frames.back().count;
    }
    return true;
  }
  bool open(bool array)
  {
    this->value();
    this->Frames.push_back({ array, 0, {} });
    return true;
  }
  bool close()
  {
    this->Frames.pop_back();
    return true;
  }

  // The path of the value about to be read, as the scene's errors write it: objects[0].position[0].
  std::string path() const
  {
    std::string path;
    for (size_t i = 0; i < this->Frames.size(); ++i)
    {
      const Frame& frame = this->Frames[i];
      const bool innermost = i + 1 == this->Frames.size();
      if (frame.array)
      {
        path += "[" + std::to_string(innermost ? frame.count : frame.count - 1) + "]";
      }
      else
      {
        path += (path.empty() ? "" : ".") + frame.key;
      }
    }
    return path;
  }

  const std::string& File;
  std::vector<Frame> Frames;
};

// nlohmann says "parse error at line 3, column 5: syntax error ..."; keep line and reason.
std::string syntaxError(const json::parse_error& error)
{
  std::string what = error.what();
  const size_t at = what.find(" at line ");
  return at == std::string::npos ? what : what.substr(at + 4);
}
}

json readJsonFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  // The lab's own words, not nlohmann's, whose message for no input changed in 3.11.
  if (in.is_open() && (in >> std::ws).peek() == std::ifstream::traits_type::eof())
  {
    throw Error(exitcode::badInput, path + ": no JSON value: the file is empty");
  }
  json document;
  try
  {
    PathKeepingBuilder builder(document, path);
    json::sax_parse(in, &builder);
  }
  catch (const json::parse_error& e)
  {
    throw Error(exitcode::badInput, path + ": " + syntaxError(e));
  }
  return document;
}
}
