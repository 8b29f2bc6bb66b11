#include "LabFrameBudget.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lablight
{
namespace
{
constexpr size_t remembered = 5;     // frames: enough that one slow frame moves nothing
constexpr double aimOfBudget = 0.8;  // aims below the budget, so that a noisy frame stays within it
constexpr double step = 0.25;        // factors are multiples of this: the size changes only when it pays
}

LabFrameBudget::LabFrameBudget(double budgetMs, double maxFactor)
  : BudgetMs(budgetMs)
  , MaxFactor(maxFactor)
{
}

void LabFrameBudget::frameDrawn(double factor, double ms)
{
  this->FullSizeMs.push_back(ms * factor * factor);
  if (this->FullSizeMs.size() > remembered)
  {
    this->FullSizeMs.pop_front();
  }
  this->choose();
}

void LabFrameBudget::stillDrawn(double ms)
{
  // Only the first motion starts from a full frame: the last motion's frames, drawn as the
  // next will be (the meshes' copies, the reduced size's fixed costs), guess it better.
  if (this->FullSizeMs.empty())
  {
    this->FullSizeMs.assign(1, ms);
    this->choose();
  }
}

void LabFrameBudget::choose()
{
  std::vector<double> sorted(this->FullSizeMs.begin(), this->FullSizeMs.end());
  std::sort(sorted.begin(), sorted.end());
  const double fullSize = sorted[sorted.size() / 2];
  // A fixed cost per frame (geometry, the swap) makes the time fall slower than the pixels:
  // the guess then grows with the factor until the aim is met, or the factor is at its most.
  const double wanted = std::sqrt(fullSize / (aimOfBudget * this->BudgetMs));
  this->Factor = std::clamp(std::ceil(wanted / step) * step, 1.0, this->MaxFactor);
}
}
