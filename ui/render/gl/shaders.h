// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace sc::shaders {

/// GLSL 3.30 core sources of the renderer's programs. Every coordinate they
/// see is in device pixels, y down; uViewport maps them to clip space.
///
/// They are written for llvmpipe as much as for GPUs: llvmpipe evaluates
/// every branch of a shader and pays dearly for texture filtering, so each
/// program does one kind of thing, the big areas go through the cheapest
/// ones and nothing samples a filtered texture. The slate itself is no
/// shader at all but two clears.

/// Flat fills of pixel-aligned rectangles: a constant colour, nothing else.
extern const char *const kFillVertex;
extern const char *const kFillFragment;

/// Rounded rectangles with an optional inner stroke, one instance each.
extern const char *const kRectVertex;
extern const char *const kRectFragment;

/// Analytic-antialiased segments, solid or dashed, with chalk grain. Built
/// with kWaveDefine, the same source draws wavy lines (dribbles): a program
/// apart, so that no other line pays for the sine.
extern const char *const kSegmentVertex;
extern const char *const kSegmentFragment;
extern const char *const kWaveDefine;

/// Discs and rings, optionally dashed, with an optional inner stroke.
extern const char *const kCircleVertex;
extern const char *const kCircleFragment;

/// Filled triangles (arrowheads).
extern const char *const kTriangleVertex;
extern const char *const kTriangleFragment;

/// Glyph quads reading the 8-bit coverage atlas texel for texel.
extern const char *const kGlyphVertex;
extern const char *const kGlyphFragment;

} // namespace sc::shaders
