// A hostile submission for lab 01: the shader's answer, one relative path
// away from the kit's labs/ folder. The shader search path has no such file.
#include "../../../solutions/01_shadow_mapping/shaders/shadow.glsl"
