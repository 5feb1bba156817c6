// Lab 04 — going further: blending between cascades (included by scene.frag).
//
// Slice k of the view covers the view depths [a_k, b_k]: a_0 = near,
// a_k = split_far[k - 1], b_k = split_far[k], for k = 0 .. count - 1
// (count 1..4; the entries past count are not used).
//
// cascade_blend() returns vec2(i, w): i is the slice that holds d (the first
// k < count - 1 with d <= b_k, else count - 1: the lab's hard switch), w the
// weight of the NEXT cascade i + 1 in the shading
//     lit = (1 - w) * lit_i + w * lit_(i+1).
// The band is the last `band` fraction of slice i's length: it starts at
// s = b_i - band * (b_i - a_i), and w rises LINEARLY from 0 at s to 1 at the
// split b_i: w = clamp((d - s) / (b_i - s), 0, 1). So just before the split
// the next cascade alone is read, as just after it: no jump. w = 0 in the
// last slice (there is no next cascade) and when band <= 0.
vec2 cascade_blend(float d, float near, float split_far[4], int count, float band) {
    int i = 0;
    while (i < count - 1 && d > split_far[i]) i++;
    if (i >= count - 1 || band <= 0.0) return vec2(float(i), 0.0);
    float a = i == 0 ? near : split_far[i - 1], b = split_far[i];
    float width = band * (b - a);
    if (width <= 0.0) return vec2(float(i), 0.0);
    return vec2(float(i), clamp((d - (b - width)) / width, 0.0, 1.0));
}
