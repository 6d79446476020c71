// Skinning in the vertex shader, shared by the figure's display shader and
// the readback shader (so the e2e test reads back what the figure draws).
// The CPU reference is src/core/skinning.ts (skinLBS, skinDQS) and
// src/core/dualquat.ts (blend): same steps, same order.
//
// Bones come as uniform arrays (three.js uploads a Float32Array as is):
// 16 numbers per bone for LBS, 8 for DQS (real part, then dual part, each
// [x, y, z, w]). BONE_COUNT (the arrays' size, at least the skeleton's
// bones) and SKIN_DQS are #defines set by the material.
precision highp float;
precision highp int;

#ifdef SKIN_DQS
uniform vec4 boneDualQuats[2 * BONE_COUNT];
#else
uniform mat4 boneMatrices[BONE_COUNT];
#endif

in vec4 skinIndex;
in vec4 skinWeight;

#ifndef SKIN_DQS
// LBS: the weighted sum of the bones' skinning matrices, entry by entry.
mat4 blendBoneMatrices(ivec4 j, vec4 w) {
  return w.x * boneMatrices[j.x] + w.y * boneMatrices[j.y] + w.z * boneMatrices[j.z] + w.w * boneMatrices[j.w];
}

// v' = (sum of w_k C_j(k)) v.
vec3 skinLBS(vec3 v, ivec4 j, vec4 w) {
  return (blendBoneMatrices(j, w) * vec4(v, 1.0)).xyz;
}
#endif

#ifdef SKIN_DQS
// DLB: antipodality to the pivot (the largest weight, the first of equals;
// a dot product of exactly 0 does not flip), then the weighted sum. The
// dual-number norm is applied by the caller (dividing by |real|^2).
void blendDualQuats(ivec4 j, vec4 w, out vec4 real, out vec4 dual) {
  int p = j.x;
  float wp = w.x;
  if (w.y > wp) { p = j.y; wp = w.y; }
  if (w.z > wp) { p = j.z; wp = w.z; }
  if (w.w > wp) p = j.w;
  vec4 pivot = boneDualQuats[2 * p];
  vec4 r0 = boneDualQuats[2 * j.x], r1 = boneDualQuats[2 * j.y];
  vec4 r2 = boneDualQuats[2 * j.z], r3 = boneDualQuats[2 * j.w];
  vec4 s = w;
  if (dot(r0, pivot) < 0.0) s.x = -s.x;
  if (dot(r1, pivot) < 0.0) s.y = -s.y;
  if (dot(r2, pivot) < 0.0) s.z = -s.z;
  if (dot(r3, pivot) < 0.0) s.w = -s.w;
  real = s.x * r0 + s.y * r1 + s.z * r2 + s.w * r3;
  dual = s.x * boneDualQuats[2 * j.x + 1] + s.y * boneDualQuats[2 * j.y + 1]
       + s.z * boneDualQuats[2 * j.z + 1] + s.w * boneDualQuats[2 * j.w + 1];
}

// The motion of the blended dual quaternion applied to v, normalised by the
// dual-number norm: R(real) v + t with t = 2 (dual real*)_vec / |real|^2
// (the dual part's component along the real part only changes the scalar
// part, so it drops out). Not the 8-number length, which would shrink t.
vec3 skinDQS(vec3 v, ivec4 j, vec4 w) {
  vec4 real, dual;
  blendDualQuats(j, w, real, dual);
  float k = 2.0 / dot(real, real);
  vec3 r = real.xyz;
  vec3 c = cross(r, v) + real.w * v;
  vec3 t = real.w * dual.xyz - dual.w * r + cross(r, dual.xyz);
  return v + k * (cross(r, c) + t);
}

// Normals turn with the blended rotation only.
vec3 skinDQSNormal(vec3 n, ivec4 j, vec4 w) {
  vec4 real, dual;
  blendDualQuats(j, w, real, dual);
  vec3 r = real.xyz;
  return n + (2.0 / dot(real, real)) * cross(r, cross(r, n) + real.w * n);
}
#endif

// The method the material was made for (SKIN_DQS or not), on this vertex's influences.
vec3 skinPosition(vec3 v) {
  ivec4 j = ivec4(skinIndex);
#ifdef SKIN_DQS
  return skinDQS(v, j, skinWeight);
#else
  return skinLBS(v, j, skinWeight);
#endif
}

vec3 skinNormal(vec3 n) {
  ivec4 j = ivec4(skinIndex);
#ifdef SKIN_DQS
  return skinDQSNormal(n, j, skinWeight);
#else
  return mat3(blendBoneMatrices(j, skinWeight)) * n;
#endif
}
