// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/shaders.h"

namespace sc::shaders {

// Device pixels (y down) to clip space, shared by the instanced programs.
#define SC_GLSL_CLIP                                                                               \
    "vec4 toClip(vec2 p) { return vec4(p.x / uViewport.x * 2.0 - 1.0, "                            \
    "1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0); }\n"

const char *const kBoardVertex = R"(#version 330 core
void main()
{
    // One triangle covering the viewport.
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char *const kBoardFragment = R"(#version 330 core
uniform vec2 uViewport;
uniform vec4 uField; // x0, y0, x1, y1 in device pixels, y down
uniform vec3 uSlate;
uniform vec3 uSurface;
out vec4 oColor;

void main()
{
    vec2 p = vec2(gl_FragCoord.x, uViewport.y - gl_FragCoord.y);
    bool inside = all(greaterThanEqual(p, uField.xy)) && all(lessThan(p, uField.zw));
    vec3 color = inside ? uSurface : uSlate;
    vec2 c = p / uViewport - 0.5;
    color *= 1.06 - 0.5 * dot(c, c);
    // Chalk dust: a fine per-pixel grain, a cheap hash rather than a texture.
    vec3 q = fract(vec3(floor(p).xyx) * 0.1031);
    q += dot(q, q.yzx + 33.33);
    color += (fract((q.x + q.y) * q.z) - 0.5) * 0.018;
    oColor = vec4(color, 1.0);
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

const char *const kShapeVertex = "#version 330 core\n"
                                 "uniform vec2 uViewport;\n" SC_GLSL_CLIP R"(
layout(location = 0) in vec4 iA;
layout(location = 1) in vec4 iB;
layout(location = 2) in vec4 iFill;
layout(location = 3) in vec4 iStroke;
layout(location = 4) in vec4 iC;
out vec2 vLocal;
flat out vec4 vA;
flat out vec4 vB;
flat out vec4 vFill;
flat out vec4 vStroke;
flat out vec4 vC;

void main()
{
    const float aa = 1.0;
    int kind = int(iC.x + 0.5);
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
    vec2 pos;
    if (kind == 0) {
        // Segment: a quad along the line, local x along, y across.
        vec2 d = iA.zw - iA.xy;
        float len = length(d);
        vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
        vec2 nrm = vec2(-dir.y, dir.x);
        float ext = iB.x + abs(iC.y) + aa;
        vLocal = vec2(corner.x < 0.0 ? -ext : len + ext, corner.y * ext);
        pos = iA.xy + dir * vLocal.x + nrm * vLocal.y;
    } else if (kind == 3) {
        vec2 lo = min(min(iA.xy, iA.zw), iB.xy) - aa;
        vec2 hi = max(max(iA.xy, iA.zw), iB.xy) + aa;
        pos = mix(lo, hi, corner * 0.5 + 0.5);
        vLocal = pos;
    } else {
        vLocal = corner * (iA.z + aa);
        pos = iA.xy + vLocal;
    }
    vA = iA;
    vB = iB;
    vFill = iFill;
    vStroke = iStroke;
    vC = iC;
    gl_Position = toClip(pos);
}
)";

const char *const kShapeFragment = R"(#version 330 core
in vec2 vLocal;
flat in vec4 vA;
flat in vec4 vB;
flat in vec4 vFill;
flat in vec4 vStroke;
flat in vec4 vC;
out vec4 oColor;

// Distance along a dash pattern: 0 inside a dash, else to the nearest dash.
float dashDistance(float s, float dash, float gap)
{
    float period = dash + gap;
    float m = mod(s, period) - 0.5 * dash;
    m -= period * step(0.5 * period, m);
    return max(abs(m) - 0.5 * dash, 0.0);
}

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

// Signed distance to a triangle (after Inigo Quilez), negative inside.
float triangleDistance(vec2 p, vec2 p0, vec2 p1, vec2 p2)
{
    vec2 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
    vec2 v0 = p - p0, v1 = p - p1, v2 = p - p2;
    vec2 pq0 = v0 - e0 * clamp(dot(v0, e0) / dot(e0, e0), 0.0, 1.0);
    vec2 pq1 = v1 - e1 * clamp(dot(v1, e1) / dot(e1, e1), 0.0, 1.0);
    vec2 pq2 = v2 - e2 * clamp(dot(v2, e2) / dot(e2, e2), 0.0, 1.0);
    float s = sign(cross2(e0, e2));
    vec2 d = min(min(vec2(dot(pq0, pq0), s * cross2(v0, e0)),
                     vec2(dot(pq1, pq1), s * cross2(v1, e1))),
                 vec2(dot(pq2, pq2), s * cross2(v2, e2)));
    return -sqrt(d.x) * sign(d.y);
}

void main()
{
    int kind = int(vC.x + 0.5);
    float dist;
    float strokeWidth = 0.0;
    if (kind == 0) {
        float len = length(vA.zw - vA.xy);
        float along = vLocal.x;
        float across = vLocal.y;
        if (vC.w > 0.0) {
            // Wavy line: distance to a sine, first-order corrected by its slope.
            float k = 6.2831853 / vC.w;
            float slope = vC.y * k * cos(k * along);
            across = (across - vC.y * sin(k * along)) * inversesqrt(1.0 + slope * slope);
        }
        float outside = max(max(-along, along - len), 0.0);
        if (vB.y > 0.0)
            outside = max(outside, dashDistance(along + vB.w, vB.y, vB.z));
        dist = length(vec2(outside, across)) - vB.x;
    } else if (kind == 1) {
        float r = length(vLocal);
        dist = r - vA.z;
        if (vA.w > 0.0)
            dist = max(dist, vA.w - r);
        if (vB.x > 0.0) {
            float s = (atan(vLocal.y, vLocal.x) + 3.14159265) * vA.z;
            dist = max(dist, dashDistance(s, vB.x, vB.y));
        }
        strokeWidth = vC.y;
    } else {
        dist = triangleDistance(vLocal, vA.xy, vA.zw, vB.xy);
    }
    float coverage = clamp(0.5 - dist, 0.0, 1.0);
    vec4 color = mix(vFill, vStroke, clamp(dist + strokeWidth + 0.5, 0.0, 1.0) *
                                     step(0.001, strokeWidth));
    // Chalk grain: a per-pixel hash thins the stroke a little here and there.
    vec3 q = fract(vec3(floor(gl_FragCoord.xyx)) * 0.1031);
    q += dot(q, q.yzx + 33.33);
    coverage *= 1.0 - vC.z * fract((q.x + q.y) * q.z);
    oColor = color * coverage;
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

} // namespace sc::shaders
