// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace sc::shaders {

/// GLSL 3.30 core sources of the renderer's programs. Every coordinate they
/// see is in device pixels, y down; uViewport maps them to clip space.
///
/// They are written for llvmpipe as much as for GPUs: llvmpipe evaluates
/// every branch of a shader and pays dearly for texture filtering, so each
/// program does one kind of thing, the big areas go through the cheapest
/// ones and nothing samples a filtered texture.

/// The board's background in one opaque pass: slate with a vignette, the
/// playing surface a shade lighter, a fine chalk-dust grain.
extern const char *const kBoardVertex;
extern const char *const kBoardFragment;

/// Rounded rectangles with an optional inner stroke, one instance each.
extern const char *const kRectVertex;
extern const char *const kRectFragment;

/// Analytic-antialiased segments (solid, dashed, wavy), circles and rings
/// (optionally dashed, with a stroke) and triangles.
extern const char *const kShapeVertex;
extern const char *const kShapeFragment;

/// Glyph quads reading the 8-bit coverage atlas texel for texel.
extern const char *const kGlyphVertex;
extern const char *const kGlyphFragment;

} // namespace sc::shaders
