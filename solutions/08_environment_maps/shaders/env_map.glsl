// Lab 08 — environment maps: reference solution of the GLSL half, the
// kit's own mappings (common/shaders/env_map_reference.glsl, which the labs
// after this one use).
#include "env_map_reference.glsl"
