#version 330 core
// Lab 06, going further: the sides of the shadow volumes, extruded on the GPU.
//
// The lab draws each caster as GL_TRIANGLES_ADJACENCY: per triangle six
// vertices, gl_in[0..5].gl_Position, in world space (w = 1). The triangle
// itself is gl_in[0], gl_in[2], gl_in[4] (counter-clockwise seen from
// outside, as the mesh has it); gl_in[1], gl_in[3] and gl_in[5] are the
// third vertices of its neighbours across the edges 0-2, 2-4 and 4-0.
//
// Emit what extrude_silhouette() writes, for the silhouette edges among this
// triangle's three: each such edge once in all (not once from each of its
// two triangles), as a quad reaching from the edge to its copy moved
// u_distance away from the light, facing out of the volume; each quad as
// two triangles, one after the other (a strip of four vertices, then
// EndPrimitive()), gl_Position = u_view_proj * the world-space corner.
//
// The grader captures what this emits (with u_view_proj the identity) and
// compares it with the silhouette and the quads defined in the README.
layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 12) out;

uniform mat4 u_view_proj; // world -> clip space
uniform vec4 u_light;     // w = 1: a point light at xyz; w = 0: a directional light towards xyz (unit)
uniform float u_distance; // how far the quads reach away from the light

void main() {
    // TODO(lab): which of the triangle's edges are silhouette edges (this
    // triangle faces the light, the neighbour across the edge does not), and
    // a quad for each, wound as extrude_silhouette() winds it. Until then
    // nothing is emitted: with extrusion=gpu there are no shadows.
}
