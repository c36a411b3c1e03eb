#pragma once
// Items placed left to right that wrap to the next line when the next one would not fit the
// window (ImGui has no flow layout of its own).

namespace vfc {

// Call before every item but the first, with the item's width: continues the line if it fits.
void sameLineIfFits(float itemWidth);

}  // namespace vfc
