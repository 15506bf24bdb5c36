#version 450
// A translucent rectangle over the frame in the HUD's pixels (engine/render/panel_fill.h): the status panel's fill.
// Two triangles as Dear ImGui's rectangle has them (top left, top right, bottom right; top left, bottom right,
// bottom left), placed as its Vulkan backend places its vertices: pixels x scale + translate.
layout(push_constant) uniform Panel {
  vec2 scale;
  vec2 translate;
  vec4 rect;  // x0, y0, x1, y1
  vec4 colour;
} panel;

void main() {
  const int corners[6] = int[6](0, 1, 2, 0, 2, 3);
  const int c = corners[gl_VertexIndex];
  const vec2 p = vec2(c == 1 || c == 2 ? panel.rect.z : panel.rect.x, c >= 2 ? panel.rect.w : panel.rect.y);
  gl_Position = vec4(p * panel.scale + panel.translate, 0, 1);
}
