#pragma once
// A frame drawn offscreen, anti-aliased by accumulation (render/antialias.h) or not.

#include "offscreen_context.h"
#include "renderer.h"

namespace a3::app {

/// Draws g into the context once (antialias false) or once per kJitter4 offset, and leaves the
/// (averaged) picture in the context's buffer, where a HUD may be drawn over it; returns it.
render::Image drawFrame(OffscreenContext& context, render::Renderer& renderer, const Geometry& g,
                        const render::View& view, const render::DrawOptions& options,
                        bool antialias);

}  // namespace a3::app
