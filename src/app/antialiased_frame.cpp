#include "antialiased_frame.h"

#include "antialias.h"

namespace a3::app {

render::Image drawFrame(OffscreenContext& context, render::Renderer& renderer, const Geometry& g,
                        const render::View& view, const render::DrawOptions& options,
                        bool antialias) {
  if (!antialias) {
    renderer.draw(g, view, options);
    return context.image();
  }
  render::Accumulator sum;
  for (const auto& d : render::kJitter4) {
    renderer.draw(g, render::jittered(view, d[0], d[1]), options);
    sum.add(context.image());
  }
  render::Image img = sum.average();
  context.setImage(img);
  return img;
}

}  // namespace a3::app
