#version 330 core
// Lab 06, going further: the sides of the shadow volumes, extruded on the GPU
// (the solution). The triangle is gl_in[0], gl_in[2], gl_in[4]; gl_in[1],
// gl_in[3], gl_in[5] are the third vertices of its neighbours across the
// edges 0-2, 2-4 and 4-0. Each silhouette edge is emitted by the one of its
// two triangles that faces the light, so once.
layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 12) out;

uniform mat4 u_view_proj; // world -> clip space
uniform vec4 u_light;     // w = 1: a point light at xyz; w = 0: a directional light towards xyz (unit)
uniform float u_distance; // how far the quads reach away from the light

// Whether the triangle (a, b, c) faces the light: its geometric normal
// against the direction to the light from its first vertex, as
// faces_light() decides it.
bool faces_light(vec3 a, vec3 b, vec3 c) {
    vec3 to_light = u_light.w == 0.0 ? u_light.xyz : u_light.xyz - a;
    return dot(cross(b - a, c - a), to_light) > 0.0;
}

// p moved u_distance away from the light.
vec3 moved(vec3 p) {
    vec3 away = u_light.w == 0.0 ? -u_light.xyz : normalize(p - u_light.xyz);
    return p + u_distance * away;
}

void corner(vec3 p) {
    gl_Position = u_view_proj * vec4(p, 1.0);
    EmitVertex();
}

// The side of silhouette edge a -> b (as the light-facing triangle runs
// through it): it continues that triangle's surface, so it runs through
// the edge b -> a: the quad b, a, a', b' as the strip b, a, b', a'.
void side(vec3 a, vec3 b) {
    corner(b);
    corner(a);
    corner(moved(b));
    corner(moved(a));
    EndPrimitive();
}

void main() {
    vec3 v[6];
    for (int i = 0; i < 6; i++) v[i] = gl_in[i].gl_Position.xyz;
    if (!faces_light(v[0], v[2], v[4])) return;
    for (int k = 0; k < 6; k += 2) {
        vec3 a = v[k], b = v[(k + 2) % 6];
        // The neighbour runs through the edge the other way: (a, n, b).
        if (!faces_light(a, v[k + 1], b)) side(a, b);
    }
}
