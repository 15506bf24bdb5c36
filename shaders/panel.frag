#version 450
// The panel's one colour, blended over the frame as Dear ImGui blends (engine/render/panel_fill.cpp).
layout(push_constant) uniform Panel {
  vec2 scale;
  vec2 translate;
  vec4 rect;
  vec4 colour;
} panel;

layout(location = 0) out vec4 fragColour;

void main() { fragColour = panel.colour; }
