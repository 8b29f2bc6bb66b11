#include "LabNumbers.h"

#include <cmath>
#include <sstream>

namespace lablight
{
std::optional<std::vector<double>> parseNumbers(const std::string& text, size_t count)
{
  std::vector<double> numbers;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    size_t used = 0;
    try
    {
      numbers.push_back(std::stod(item, &used));
    }
    catch (const std::exception&)
    {
      return std::nullopt;
    }
    if (used != item.size() || !std::isfinite(numbers.back()))
    {
      return std::nullopt;
    }
  }
  if (numbers.size() != count || (!text.empty() && text.back() == ','))
  {
    return std::nullopt;
  }
  return numbers;
}
}
