// A JSON value with its key path, for checks whose errors name the file and the path
// ("lab8.json: lights[1].rnage: unknown key"): scene files and batch manifests.
#ifndef LabCheckedJson_h
#define LabCheckedJson_h

#include "LabError.h"
#include "LabExitCode.h"
#include "LabValueRanges.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace lablight
{
class Checked
{
public:
  Checked(const nlohmann::json& value, std::string path, const std::string& file)
    : Value(value)
    , Path(std::move(path))
    , File(file)
  {
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    throw Error(exitcode::badInput, this->File + ": " + (this->Path.empty() ? "" : this->Path + ": ") + what);
  }

  const std::string& path() const { return this->Path; }

  void onlyKeys(std::initializer_list<const char*> keys) const
  {
    if (!this->Value.is_object())
    {
      this->fail("expected an object, got " + std::string(this->Value.type_name()));
    }
    for (const auto& item : this->Value.items())
    {
      bool known = false;
      for (const char* key : keys)
      {
        known = known || item.key() == key;
      }
      if (!known)
      {
        this->at(item.key().c_str()).fail("unknown key");
      }
    }
  }

  bool has(const char* key) const { return this->Value.contains(key); }
  bool isNumber() const { return this->Value.is_number(); }

  Checked at(const char* key) const
  {
    if (!this->Value.contains(key))
    {
      Checked(this->Value, this->child(key), this->File).fail("missing key");
    }
    return Checked(this->Value.at(key), this->child(key), this->File);
  }

  std::vector<Checked> array() const
  {
    if (!this->Value.is_array())
    {
      this->fail("expected an array, got " + std::string(this->Value.type_name()));
    }
    std::vector<Checked> items;
    for (size_t i = 0; i < this->Value.size(); ++i)
    {
      items.emplace_back(this->Value[i], this->Path + "[" + std::to_string(i) + "]", this->File);
    }
    return items;
  }

  double number(ValueRange bounds) const
  {
    if (!this->Value.is_number())
    {
      this->fail("expected a number, got " + std::string(this->Value.type_name()));
    }
    const double value = this->Value.get<double>();
    if (!inside(value, bounds))
    {
      this->fail(outOfRange(value, bounds));
    }
    return value;
  }

  long long integer(long long low, long long high) const
  {
    const double value = this->number({ double(low), double(high) });
    if (std::floor(value) != value)
    {
      this->fail("expected a whole number, got " + describe(value));
    }
    return static_cast<long long>(value);
  }

  bool boolean() const
  {
    if (!this->Value.is_boolean())
    {
      this->fail("expected true or false, got " + std::string(this->Value.type_name()));
    }
    return this->Value.get<bool>();
  }

  std::string string() const
  {
    if (!this->Value.is_string())
    {
      this->fail("expected a string, got " + std::string(this->Value.type_name()));
    }
    return this->Value.get<std::string>();
  }

  std::string oneOf(std::initializer_list<const char*> choices) const
  {
    const std::string value = this->string();
    std::string list;
    for (const char* choice : choices)
    {
      if (value == choice)
      {
        return value;
      }
      list += std::string(list.empty() ? "" : ", ") + choice;
    }
    this->fail("unknown value '" + value + "' (expected " + list + ")");
  }

  Vec3 vec3(ValueRange bounds) const
  {
    const std::vector<Checked> items = this->array();
    if (items.size() != 3)
    {
      this->fail("expected 3 numbers, got " + std::to_string(items.size()));
    }
    return { items[0].number(bounds), items[1].number(bounds), items[2].number(bounds) };
  }

  Vec3 direction() const
  {
    const Vec3 value = this->vec3(range::coordinate);
    if (std::string why = directionProblem(value); !why.empty())
    {
      this->fail(why);
    }
    return value;
  }

  std::string modelPath(const std::filesystem::path& folder) const
  {
    const std::string given = this->string();
    const std::filesystem::path path =
      std::filesystem::path(given).is_absolute() ? std::filesystem::path(given) : folder / given;
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
    {
      this->fail("no such file '" + given + "'");
    }
    return path.lexically_normal().string();
  }

private:
  std::string child(const char* key) const { return this->Path.empty() ? key : this->Path + "." + key; }

  const nlohmann::json& Value;
  std::string Path;
  const std::string& File;
};
}

#endif
