#pragma once
// The point-agent model in continuous time (docs/continuous-points.md).
//
// An agent of radius 0 without a shape is a point. Two point agents collide when they are at
// the same point less than kPointHeadway apart in time: agent i at point p at time t, agent j
// at p at time t', |t - t'| < kPointHeadway. Exactly kPointHeadway apart is not a collision,
// so the set of collision-free plans is closed and a cheapest plan exists. The rule holds at
// every point a path passes, waits or rests at (a point resting at its target from time T
// holds it for ever: another point must have left it by T - kPointHeadway), on the edges too
// (two points on one edge in opposite directions at overlapping times always collide; in the
// same direction they keep kPointHeadway apart) and where edges cross in the plane. A point
// and a disc (or a shape) collide when the point is inside the disc by more than the
// tolerance, as before: the headway is a rule between two points only.
//
// Why a separation in time, and why 1 (decided here; the continuous validator and CCBS both
// read this constant, each with its own code). Two points that must merely not coincide have
// an open set of safe plans (a start an instant later than a colliding one is safe, so "the
// latest colliding start" does not exist) and no cheapest plan may exist. Any minimum
// separation s closes the set, but CCBS's constraints then forbid windows of about s per
// split: two points that must swap ends of a row need a cost rise of 2 (one detours), and the
// number of nodes below that bound grows like (2 / s)^2 (measured: discs of radius 0.01,
// 0.005, 0.002 need 2151, 7904, 32003 nodes on the lattice swap of tests/data/points, and
// radius 5e-7 never finishes). So a separation that is tiny compared with an edge never
// terminates on such instances, in space or in time, and one of about an edge's length in
// space would make a "point" a disc of real size (which --radius already gives). A
// separation of one time unit keeps points points (they may pass arbitrarily close at
// different places) and is the continuous version of the paper's discrete model on unit
// graphs: a plan of unit moves at speed 1 without vertex, edge or swapping conflicts keeps
// it, so on 4-neighbour grids ccbs never costs more than cbs for point agents, and its splits
// forbid windows of about one time unit each, as CBS's do.
namespace mapf {

/// The minimum separation in time (time units) of two point agents at any shared point.
constexpr double kPointHeadway = 1.0;

}  // namespace mapf
