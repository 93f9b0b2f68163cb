// Shadows for lighting.fs.glsl (src/gpu/shadow_maps.h draws the maps; docs/SHADOWS.md says how).
// With PHONG_SHADOW_MAPS n the object's shadowed lights read n maps, each a square in a layer of
// one depth texture array: a directional light's cascades (as many as its first map's info.w
// says), a spot light's one map, a point light's six faces in the cube's order. LIGHT_SHADOWED
// (lighting.fs.glsl) names a light's first map, how many taps a side its filter takes
// (shadow_maps.h's filterTaps) and its first v_shadow (lighting.vs.glsl's passShadows; -1: the
// coordinates are computed here from the uniforms).

uniform highp sampler2DArrayShadow u_shadowMaps;
// Per map, fixed for the scene: the texels its taps may read (u0, v0, u1, v1), half a texel
// inside its square, and (layer, the filter's step between taps in u and v, for a point light's
// face the change of u and v per unit of right or up over the major axis).
const vec4 kShadowRect[PHONG_SHADOW_MAPS] = vec4[](PHONG_SHADOW_RECTS);
const vec3 kShadowLayer[PHONG_SHADOW_MAPS] = vec3[](PHONG_SHADOW_LAYERS);
#ifdef PHONG_POINT_FACES
// The right and up axes of each face of a point light's cube.
const vec3 kPointFace[12] = vec3[](PHONG_POINT_FACES);
#endif
// Per map: world -> (u, v in the layer, depth 0..1, w) as four columns.
uniform vec4 u_shadowMatrix[4 * PHONG_SHADOW_MAPS];
// Per map: (layer, normal offset (world units; per unit of distance for a spot or point light),
// then the filter step and a directional light's cascades, or a point light's depth z + w / m in
// a face from the major-axis distance m).
uniform vec4 u_shadowInfo[PHONG_SHADOW_MAPS];
#ifdef PHONG_SHADOW_VARYINGS
in vec4 v_shadow[PHONG_SHADOW_VARYINGS];
#endif

vec4 shadowCoord(int map, vec3 p) {
  int m = 4 * map;
  return mat4(u_shadowMatrix[m], u_shadowMatrix[m + 1], u_shadowMatrix[m + 2],
              u_shadowMatrix[m + 3]) * vec4(p, 1.0);
}

// The share of `taps` x `taps` comparisons (each a bilinear 2 x 2) around uv in which depth z is
// in front of the map in square `rect` of layer.x: the taps layer.y apart, centred on uv, none
// outside the square (one tap needs no clamp: every caller has found uv inside it).
float filtered(vec4 rect, vec2 layer, vec3 uvz, int taps) {
  float centre = float(taps - 1) * 0.5;
  float lit = 0.0;
  for (int j = 0; j < taps; ++j)
    for (int i = 0; i < taps; ++i) {
      vec2 uv = uvz.xy + (vec2(float(i), float(j)) - centre) * layer.y;
      if (taps > 1) uv = clamp(uv, rect.xy, rect.zw);
      lit += texture(u_shadowMaps, vec4(uv, layer.x, uvz.z));
    }
  return lit / float(taps * taps);
}

// Whether uv lies inside the square `rect` with room for the filter's taps `step` apart.
bool insideMap(vec4 rect, float step, vec2 uv, int taps) {
  vec2 margin = vec2(step * float(taps - 1) * 0.5);
  return all(greaterThanEqual(uv, rect.xy + margin)) && all(lessThanEqual(uv, rect.zw - margin));
}

bool insideMap(int map, vec2 uv, int taps) {
  return insideMap(kShadowRect[map], kShadowLayer[map].y, uv, taps);
}

#ifdef PHONG_POINT_FACES
// Where d (from the light), its major-axis distance `major`, falls in face `face` of the point
// light whose first map is `first`: as the face's matrix would put it, depth z + w / major.
void pointFaceCoord(int first, int face, vec3 d, float major, vec2 depth, out vec3 uvz,
                    out vec4 rect, out vec2 layer) {
  int map = first + face;
  rect = kShadowRect[map];
  layer = kShadowLayer[map].xy;
  vec2 rightUp = vec2(dot(kPointFace[2 * face], d), dot(kPointFace[2 * face + 1], d));
  uvz = vec3((rect.xy + rect.zw) * 0.5 + rightUp * (kShadowLayer[map].z / major),
             depth.x + depth.y / major);
}
#endif

// How much of the light reaches the fragment at v_posW with unit normal N: 1 lit, 0 shadowed.
// `toward` is what addLight takes: a directional light's direction, else the light's position.
float shadowVisibility(int first, int taps, int slot, int type, vec3 toward, vec3 N) {
  if (type == DIRECTIONAL) {
#ifdef PHONG_SHADOW_VARYINGS
    if (slot >= 0) {
      // The cascade chosen first and looked up once: no lookup per cascade tried. Tried from
      // the last, so the first that holds the point is the one left.
      vec4 a = v_shadow[slot], b = v_shadow[slot + 1], e = v_shadow[slot + 2];
      vec3 cascade[4] = vec3[](a.xyz, vec3(a.w, b.xy), vec3(b.zw, e.x), e.yzw);
      vec3 c = vec3(0.0, 0.0, 2.0);  // beyond every map: none holds the point
      vec4 rect = kShadowRect[first];
      vec2 layer = kShadowLayer[first].xy;
      for (int k = 3; k >= 0; --k) {
        bool here = insideMap(first + k, cascade[k].xy, taps) && cascade[k].z <= 1.0;
        c = here ? cascade[k] : c;
        rect = here ? kShadowRect[first + k] : rect;
        layer = here ? kShadowLayer[first + k].xy : layer;
      }
      bool found = c.z <= 1.0;
      return found ? filtered(rect, layer, c, taps) : 1.0;  // lit outside every cascade
    }
#endif
    float cosine = clamp(-dot(N, toward), 0.0, 1.0);
    float slope = sqrt(1.0 - cosine * cosine);
    int cascades = int(u_shadowInfo[first].w);
    for (int k = 0; k < 4; ++k) {
      if (k >= cascades) break;
      int map = first + k;
      vec3 p = v_posW + N * (u_shadowInfo[map].y * slope);
      vec3 c = shadowCoord(map, p).xyz;
      if (insideMap(map, c.xy, taps) && c.z <= 1.0)
        return filtered(kShadowRect[map], kShadowLayer[map].xy, c, taps);
    }
    return 1.0;  // outside every cascade
  }
  vec3 fromLight = v_posW - toward;
  float distance = length(fromLight);
  float cosine = clamp(-dot(N, fromLight) / distance, 0.0, 1.0);
  float slope = sqrt(1.0 - cosine * cosine);
  vec4 c;
#ifdef PHONG_SHADOW_VARYINGS
  if (slot >= 0) {
    c = v_shadow[slot] + v_shadow[slot + 1] * (distance * slope);  // a spot light's
  } else
#endif
  {
    vec4 info = u_shadowInfo[first];
    // Every face's normal offset is the same: the face is the offset point's, which then lies
    // within it however near the seam the fragment is.
    vec3 p = v_posW + N * (info.y * distance * slope);
#ifdef PHONG_POINT_FACES
    if (type == POINT) {
      // The cube's face: the axis of the largest component, X before Y before Z on a tie. Each
      // face's values are read at a constant index: no matrix picked per fragment.
      vec3 d = p - toward;
      vec3 a = abs(d);
      vec3 uvz;
      vec4 rect;
      vec2 layer;
      if (a.x >= a.y && a.x >= a.z) {
        if (d.x >= 0.0)
          pointFaceCoord(first, 0, d, a.x, info.zw, uvz, rect, layer);
        else
          pointFaceCoord(first, 1, d, a.x, info.zw, uvz, rect, layer);
      } else if (a.y >= a.z) {
        if (d.y >= 0.0)
          pointFaceCoord(first, 2, d, a.y, info.zw, uvz, rect, layer);
        else
          pointFaceCoord(first, 3, d, a.y, info.zw, uvz, rect, layer);
      } else {
        if (d.z >= 0.0)
          pointFaceCoord(first, 4, d, a.z, info.zw, uvz, rect, layer);
        else
          pointFaceCoord(first, 5, d, a.z, info.zw, uvz, rect, layer);
      }
      if (!(uvz.z <= 1.0) || !insideMap(rect, layer.y, uvz.xy, 1)) return 1.0;
      return filtered(rect, layer, uvz, taps);
    }
#endif
    c = shadowCoord(first, p);
  }
  if (c.w <= 0.0) return 1.0;
  vec3 uvz = c.xyz / c.w;
  if (uvz.z > 1.0 || !insideMap(first, uvz.xy, 1)) return 1.0;
  return filtered(kShadowRect[first], kShadowLayer[first].xy, uvz, taps);
}
