// Resultant properties of beam cross-sections: solid rectangles and circles in closed form,
// thin-walled shapes by line integrals over the section module's wall graph (area, second
// moments, St Venant torsion constant, plastic section moduli about the equal-area axes).
#pragma once

#include "macrocrash/model/model.hpp"
#include "macrocrash/section/geometry.hpp"

namespace macrocrash::model {

// width along local y, height along local z.
BeamSection solid_rectangle_section(double width, double height);
BeamSection solid_circle_section(double diameter);
// Throws section::GeometryError for geometry the wall graph rejects.
BeamSection thin_walled_section(const section::SectionSpec& spec);
// The same, on the section's principal axes: a walls section whose product of inertia is not
// negligible comes back turned onto them, with the angle its elements' frames turn by.
BeamSection principal_thin_walled_section(const section::SectionSpec& spec);

}  // namespace macrocrash::model
