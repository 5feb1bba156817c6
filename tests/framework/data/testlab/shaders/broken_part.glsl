// Included by broken_include.frag.
vec4 part() {
    return vec4(u_not_declared, 1.0);
}
