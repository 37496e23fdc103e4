// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/shaders.h"

namespace sc::shaders {

// Device pixels (y down) to clip space, shared by the instanced programs.
#define SC_GLSL_CLIP                                                                               \
    "vec4 toClip(vec2 p) { return vec4(p.x / uViewport.x * 2.0 - 1.0, "                            \
    "1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0); }\n"

const char *const kFillVertex = "#version 330 core\n"
                                "uniform vec2 uViewport;\n" SC_GLSL_CLIP R"(
layout(location = 0) in vec4 iA; // x0, y0, x1, y1
layout(location = 2) in vec4 iFill;
flat out vec4 vFill;

void main()
{
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    vFill = iFill;
    gl_Position = toClip(mix(iA.xy, iA.zw, corner));
}
)";

const char *const kFillFragment = R"(#version 330 core
flat in vec4 vFill;
out vec4 oColor;

void main()
{
    oColor = vFill;
}
)";

const char *const kRectVertex = "#version 330 core\n"
                                "uniform vec2 uViewport;\n" SC_GLSL_CLIP R"(
layout(location = 0) in vec4 iA; // centre, half size
layout(location = 1) in vec4 iB; // corner radius
layout(location = 2) in vec4 iFill;
layout(location = 3) in vec4 iStroke;
layout(location = 4) in vec4 iC; // kind, stroke width
out vec2 vLocal;
flat out vec4 vA;
flat out float vRadius;
flat out float vStrokeWidth;
flat out vec4 vFill;
flat out vec4 vStroke;

void main()
{
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
    vLocal = corner * (iA.zw + 1.0);
    vA = iA;
    vRadius = iB.x;
    vStrokeWidth = iC.y;
    vFill = iFill;
    vStroke = iStroke;
    gl_Position = toClip(iA.xy + vLocal);
}
)";

const char *const kRectFragment = R"(#version 330 core
in vec2 vLocal;
flat in vec4 vA;
flat in float vRadius;
flat in float vStrokeWidth;
flat in vec4 vFill;
flat in vec4 vStroke;
out vec4 oColor;

void main()
{
    vec2 q = abs(vLocal) - vA.zw + vRadius;
    float dist = length(max(q, 0.0)) + min(max(q.x, q.y), 0.0) - vRadius;
    float coverage = clamp(0.5 - dist, 0.0, 1.0);
    vec4 color = mix(vFill, vStroke, clamp(dist + vStrokeWidth + 0.5, 0.0, 1.0) *
                                     step(0.001, vStrokeWidth));
    oColor = color * coverage;
}
)";

// Instance attributes shared by the segment, circle and triangle programs
// (the layout of ShapeBatch::Shape) and their flat copies for the fragment
// shader.
#define SC_GLSL_SHAPE_INPUTS                                                                       \
    "layout(location = 0) in vec4 iA;\n"                                                           \
    "layout(location = 1) in vec4 iB;\n"                                                           \
    "layout(location = 2) in vec4 iFill;\n"                                                        \
    "layout(location = 3) in vec4 iStroke;\n"                                                      \
    "layout(location = 4) in vec4 iC;\n"                                                           \
    "out vec2 vLocal;\n"                                                                           \
    "flat out vec4 vA;\n"                                                                          \
    "flat out vec4 vB;\n"                                                                          \
    "flat out vec4 vFill;\n"                                                                       \
    "flat out vec4 vStroke;\n"                                                                     \
    "flat out vec4 vC;\n"                                                                          \
    "vec2 corner() { return vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0; "   \
    "}\n"                                                                                          \
    "void pass() { vA = iA; vB = iB; vFill = iFill; vStroke = iStroke; vC = iC; }\n"
#define SC_GLSL_SHAPE_VARYINGS                                                                     \
    "in vec2 vLocal;\n"                                                                            \
    "flat in vec4 vA;\n"                                                                           \
    "flat in vec4 vB;\n"                                                                           \
    "flat in vec4 vFill;\n"                                                                        \
    "flat in vec4 vStroke;\n"                                                                      \
    "flat in vec4 vC;\n"                                                                           \
    "out vec4 oColor;\n"
// Distance along a dash pattern: 0 inside a dash, else to the nearest dash.
#define SC_GLSL_DASH                                                                               \
    "float dashDistance(float s, float dash, float gap) {\n"                                       \
    "    float period = dash + gap;\n"                                                             \
    "    float m = mod(s, period) - 0.5 * dash;\n"                                                 \
    "    m -= period * step(0.5 * period, m);\n"                                                   \
    "    return max(abs(m) - 0.5 * dash, 0.0);\n"                                                  \
    "}\n"

const char *const kSegmentVertex = "#version 330 core\n"
                                   "uniform vec2 uViewport;\n" SC_GLSL_CLIP SC_GLSL_SHAPE_INPUTS R"(
void main()
{
    // A quad along the line: local x along it, y across.
    vec2 d = iA.zw - iA.xy;
    float len = length(d);
    vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
    vec2 nrm = vec2(-dir.y, dir.x);
    float ext = iB.x + abs(iC.y) + 1.0;
    vec2 c = corner();
    vLocal = vec2(c.x < 0.0 ? -ext : len + ext, c.y * ext);
    pass();
    gl_Position = toClip(iA.xy + dir * vLocal.x + nrm * vLocal.y);
}
)";

const char *const kSegmentFragment = "#version 330 core\n" SC_GLSL_SHAPE_VARYINGS SC_GLSL_DASH
                                     R"(
void main()
{
    float len = length(vA.zw - vA.xy);
    float along = vLocal.x;
    float across = vLocal.y;
#ifdef SC_WAVY
    // Distance to a sine, first-order corrected by its slope.
    float k = 6.2831853 / vC.w;
    float slope = vC.y * k * cos(k * along);
    across = (across - vC.y * sin(k * along)) * inversesqrt(1.0 + slope * slope);
#endif
    float outside = max(max(-along, along - len), 0.0);
    if (vB.y > 0.0)
        outside = max(outside, dashDistance(along + vB.w, vB.y, vB.z));
    float coverage = clamp(0.5 - (length(vec2(outside, across)) - vB.x), 0.0, 1.0);
    // Chalk grain: a cheap per-pixel hash thins the stroke here and there.
    vec2 q = fract(floor(gl_FragCoord.xy) * vec2(0.1031, 0.1030));
    q += dot(q, q.yx + 33.33);
    coverage *= 1.0 - vC.z * fract((q.x + q.y) * q.x);
    oColor = vFill * coverage;
}
)";

const char *const kWaveDefine = "#define SC_WAVY 1\n";

const char *const kCircleVertex = "#version 330 core\n"
                                  "uniform vec2 uViewport;\n" SC_GLSL_CLIP SC_GLSL_SHAPE_INPUTS R"(
void main()
{
    vLocal = corner() * (iA.z + 1.0);
    pass();
    gl_Position = toClip(iA.xy + vLocal);
}
)";

const char *const kCircleFragment = "#version 330 core\n" SC_GLSL_SHAPE_VARYINGS SC_GLSL_DASH R"(
void main()
{
    // A disc (inner radius 0) or ring, optionally dashed, with an inner stroke.
    float r = length(vLocal);
    float dist = max(r - vA.z, vA.w > 0.0 ? vA.w - r : -1e9);
    if (vB.x > 0.0) {
        float s = (atan(vLocal.y, vLocal.x) + 3.14159265) * vA.z;
        dist = max(dist, dashDistance(s, vB.x, vB.y));
    }
    float coverage = clamp(0.5 - dist, 0.0, 1.0);
    vec4 color = mix(vFill, vStroke, clamp(dist + vC.y + 0.5, 0.0, 1.0) * step(0.001, vC.y));
    oColor = color * coverage;
}
)";

const char *const kTriangleVertex =
    "#version 330 core\n"
    "uniform vec2 uViewport;\n" SC_GLSL_CLIP SC_GLSL_SHAPE_INPUTS R"(
void main()
{
    vec2 lo = min(min(iA.xy, iA.zw), iB.xy) - 1.0;
    vec2 hi = max(max(iA.xy, iA.zw), iB.xy) + 1.0;
    vLocal = mix(lo, hi, corner() * 0.5 + 0.5);
    pass();
    gl_Position = toClip(vLocal);
}
)";

const char *const kTriangleFragment = "#version 330 core\n" SC_GLSL_SHAPE_VARYINGS R"(
float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

void main()
{
    // Signed distance to the triangle (after Inigo Quilez), negative inside.
    vec2 p = vLocal, p0 = vA.xy, p1 = vA.zw, p2 = vB.xy;
    vec2 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
    vec2 v0 = p - p0, v1 = p - p1, v2 = p - p2;
    vec2 pq0 = v0 - e0 * clamp(dot(v0, e0) / dot(e0, e0), 0.0, 1.0);
    vec2 pq1 = v1 - e1 * clamp(dot(v1, e1) / dot(e1, e1), 0.0, 1.0);
    vec2 pq2 = v2 - e2 * clamp(dot(v2, e2) / dot(e2, e2), 0.0, 1.0);
    float s = sign(cross2(e0, e2));
    vec2 d = min(min(vec2(dot(pq0, pq0), s * cross2(v0, e0)),
                     vec2(dot(pq1, pq1), s * cross2(v1, e1))),
                 vec2(dot(pq2, pq2), s * cross2(v2, e2)));
    float dist = -sqrt(d.x) * sign(d.y);
    oColor = vFill * clamp(0.5 - dist, 0.0, 1.0);
}
)";

const char *const kGlyphVertex = "#version 330 core\n"
                                 "uniform vec2 uViewport;\n" SC_GLSL_CLIP R"(
layout(location = 0) in vec4 iRect;
layout(location = 1) in vec4 iUv;
layout(location = 2) in vec4 iColor;
out vec2 vTexel;
flat out vec4 vColor;

void main()
{
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    vTexel = mix(iUv.xy, iUv.zw, corner);
    vColor = iColor;
    gl_Position = toClip(iRect.xy + corner * iRect.zw);
}
)";

const char *const kGlyphFragment = R"(#version 330 core
in vec2 vTexel;
flat in vec4 vColor;
uniform sampler2D uAtlas;
out vec4 oColor;

void main()
{
    // Glyph quads sit on whole device pixels, one texel per pixel.
    oColor = vColor * texelFetch(uAtlas, ivec2(vTexel), 0).r;
}
)";

#undef SC_GLSL_CLIP
#undef SC_GLSL_SHAPE_INPUTS
#undef SC_GLSL_SHAPE_VARYINGS
#undef SC_GLSL_DASH

} // namespace sc::shaders
