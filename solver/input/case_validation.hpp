#pragma once
// Checks of a whole case that no single key can make (run after every key was read and the
// --set overrides applied), each refusing with CaseError naming the file and the key:
//  - the counts the case implies, against io/limits.hpp, before anything is allocated or
//    looped: output times, snapshots, polygon points, tables, probe arrays and rows;
//  - a case `name` is a plain name (it becomes the folder runs/<name>): not empty, no '/',
//    '\', "." or "..", no control character, at most 100 bytes; so is the name of every
//    [[probe]], [[boundary]], [[solid]] and [[water]] table, which also may not hold ',' or '"'
//    (a probe's name begins its probes.csv columns and names its files in the run folder);
//  - snapshot times within t_end (beyond a t_end shortened on the command line they are
//    skipped: `t_end_overridden`);
//  - polygons whose edges do not cross each other, and solids at least as thick as
//    half the particle spacing.
#include <string>

#include "model/case.hpp"

namespace nappe {

void validate_case(const Case& c, const std::string& file, bool t_end_overridden);

// Whether two edges of a polygon cross (at a point inside both; edges that only touch, or
// lie along each other as in the slit of a ring drawn as one polygon, do not); if so, `a`,
// `b` are the indices of two such edges (edge k runs from point k to k + 1).
bool self_intersects(const Polygon& p, std::size_t& a, std::size_t& b);

// The least thickness of a solid polygon: the least distance from a corner to an edge not
// meeting it, measured through the inside (a thin plate's thickness, a rectangle's shorter side).
double polygon_thickness(const Polygon& p);

}  // namespace nappe
