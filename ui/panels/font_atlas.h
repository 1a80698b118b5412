// ImGui's font rasterised at the layout's scale: text scaled up from a 13 px atlas (as
// FontGlobalScale does) is soft at 1.5x; an atlas built at 13 * scale px is sharp.
#pragma once

namespace semdp::ui {

// The font's size at a layout scale: round(13 * scale) px (ImGui's built-in font is 13 px).
float FontPxFor(float scale);
// Rebuilds the font atlas at FontPxFor(scale) when that differs from the current one (then
// returns true). Outside an ImGui frame, with the GL context current and the OpenGL2 backend
// initialised.
bool UseFontScale(float scale);
// The size the atlas was built at (13 before any UseFontScale). DrawDockedPanels scales text
// by FontPxFor(scale) / AtlasFontPx(): 1, sharp, when the caller rebuilt the atlas.
float AtlasFontPx();

}  // namespace semdp::ui
