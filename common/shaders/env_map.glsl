// The environment-map mappings (env.h's conventions), for every shader that
// needs them: the kit's (env_map_reference.glsl, lab 08's answers). In lab
// 08 the student's own env_map.glsl comes first on the search path.
#include "env_map_reference.glsl"
