// The image reduction factor of the frames drawn while the camera moves, chosen from the
// last frames' times so that a frame takes about the budget (docs/interaction.md).
#ifndef LabFrameBudget_h
#define LabFrameBudget_h

#include <deque>

namespace lablight
{
class LabFrameBudget
{
public:
  /// Frames are drawn at 1/factor of the window's width and height, factor 1 to `maxFactor`.
  explicit LabFrameBudget(double budgetMs, double maxFactor = 8);

  /// The factor for the next frame drawn while moving: 1 is the full size.
  double factor() const { return this->Factor; }
  /// A frame drawn while moving took `ms` at `factor`.
  void frameDrawn(double factor, double ms);
  /// A full-size still frame took `ms`: the first motion's guess, until a moving frame is drawn.
  void stillDrawn(double ms);

  double budgetMs() const { return this->BudgetMs; }

private:
  void choose();

  double BudgetMs;
  double MaxFactor;
  double Factor = 1;
  // What the last frames would have cost at full size, were their cost all in the pixels
  // (time x factor squared); the factor puts their median on the aim.
  std::deque<double> FullSizeMs;
};
}

#endif
