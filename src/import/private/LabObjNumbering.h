// Numbers for names (materials, parts) in the order of their first use, the same way in
// each piece's parse and in the merge of the pieces.
#ifndef LabObjNumbering_h
#define LabObjNumbering_h

#include "LabObjPart.h"

#include <cstdint>
#include <functional>
#include <map>
#include <tuple>
#include <vector>

namespace lablight::obj
{
struct PartOrder
{
  bool operator()(const Part& a, const Part& b) const
  {
    return std::tie(a.object, a.group) < std::tie(b.object, b.group);
  }
};

template <typename Key, typename Order = std::less<Key>>
class Numbering
{
public:
  /// Numbers `keys` from 0 as they are (the names already known), `keys` then grows.
  explicit Numbering(std::vector<Key>& keys)
    : Keys(keys)
  {
    for (size_t k = 0; k < keys.size(); ++k)
    {
      this->Numbers.emplace(keys[k], static_cast<std::int32_t>(k));
    }
  }

  /// The number of `key`; a new key is appended to the keys, and `added` is set.
  std::int32_t number(const Key& key, bool& added)
  {
    const auto [at, isNew] = this->Numbers.emplace(key, static_cast<std::int32_t>(this->Keys.size()));
    added = isNew;
    if (isNew)
    {
      this->Keys.push_back(key);
    }
    return at->second;
  }

private:
  std::vector<Key>& Keys;
  std::map<Key, std::int32_t, Order> Numbers;
};
}

#endif
