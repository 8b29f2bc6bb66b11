// Whether a map can cut a surface out, so that the shader needs its discard: a fragment shader
// that may discard loses llvmpipe's early depth test, and every hidden fragment is shaded
// (lab8's textured crates cost 40% more so).
#ifndef LabCutouts_h
#define LabCutouts_h

class vtkTexture;

namespace lablight
{
/// True unless every texel's alpha is 0.5 or more (or the image has no alpha), as far as the
/// texture's image says: one not read yet, or coloured through a lookup table, can. The scan is
/// made once for each state of the image.
bool mayCutOut(vtkTexture* texture);
}

#endif
