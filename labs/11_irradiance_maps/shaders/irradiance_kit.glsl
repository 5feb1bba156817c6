// Lab 11: what the kit gives your irradiance.glsl (the lab's shaders
// include this file before yours): the methods, the maps and coefficients
// the lab made from your C, and the glossy chain.
#include "sh.glsl"

const float PI = 3.14159265358979;
const int METHOD_MAP = 0, METHOD_SH9 = 1, METHOD_SH = 2;

// METHOD_*: where the diffuse irradiance comes from. The lab compiles its
// shaders once per method (LAB11_METHOD), so that a software rasteriser,
// which runs every branch a uniform picks between, runs only the method's.
#ifdef LAB11_METHOD
const int u_method = LAB11_METHOD;
#else
uniform int u_method;
#endif
uniform samplerCube u_irradiance; // the brute-force irradiance map: E(n) itself (not E / pi), linear
uniform vec3 u_sh[9];             // the environment's first nine SH coefficients (your project_sh)

// METHOD_SH: the irradiance's own coefficients, E_lm = A_l L_lm (your
// cosine_band), for u_sh_count = bands^2 of them.
uniform vec3 u_sh_e[25];
uniform int u_sh_count;
vec3 irradiance_bands(vec3 n) { return sh_eval25(u_sh_e, u_sh_count, n); }

// The glossy chain: level 0 the environment, level k = 1 .. GLOSSY_TOP the
// environment through the normalised Phong lobe of exponent 4^(5 - k)
// (256, 64, 16, 4, 1), linear between levels.
uniform samplerCube u_glossy;
const float GLOSSY_TOP = 5.0;
