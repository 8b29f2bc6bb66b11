// The grammar of --light: a light's parameters (LabLightParameters.h) on one line.
#ifndef LabLightOption_h
#define LabLightOption_h

#include "LabLightParameters.h"

#include <string>

namespace lablight
{
/// Parses one --light value: dir:DX,DY,DZ[:color=R,G,B][:ambient=A][:specular=S] or
/// point:X,Y,Z[:range=R|:att=KC,KL,KQ][:color=...][:ambient=...][:specular=...]; what is not
/// given keeps its default. Throws Error (bad usage) naming the option and the mistake.
LightParameters parseLightOption(const std::string& text);
}

#endif
