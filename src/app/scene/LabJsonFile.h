// Reading a JSON file whole, with errors that name the line and column (and, for a number
// beyond the range of a double, the key path).
#ifndef LabJsonFile_h
#define LabJsonFile_h

#include <nlohmann/json.hpp>

#include <string>

namespace lablight
{
/// The document in the file; throws Error (bad input) for a file that cannot be read or
/// is no JSON ("lab8.json: line 3, column 14: syntax error ...").
nlohmann::json readJsonFile(const std::string& path);
}

#endif
