// Numbers as the command line writes them: "X,Y,Z", "R,G,B", "0.5".
#ifndef LabNumbers_h
#define LabNumbers_h

#include <optional>
#include <string>
#include <vector>

namespace lablight
{
/// "X,Y,Z" (or any count of numbers); nothing when the text is not exactly that.
std::optional<std::vector<double>> parseNumbers(const std::string& text, size_t count);
}

#endif
