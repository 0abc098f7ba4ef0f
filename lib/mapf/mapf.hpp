#pragma once
/// \file mapf.hpp
/// \brief mapf's core library in one include: the MAPF model of Stern et al. (SoCS 2019),
/// the solvers by name, the independent validator and the file formats.
///
/// The terms are the paper's:
/// - a Problem is a graph (a 2^k-neighbour Grid, or a roadmap Graph), agents each with a
///   source and a target (Agent::start, Agent::goal), and the Rules: which conflicts are
///   forbidden (vertex, edge, following, cycle, swapping), what an agent does at its target
///   (stay, disappear) and the objective (sum of costs, makespan, sum of fuel);
/// - a Plan holds one timed path per agent (discrete plans have integer times);
/// - a solver is picked by name (mapf::solvers() lists them) and returns a SolveResult with a
///   status, the plan, its costs and statistics;
/// - mapf::validate checks any plan with code that shares nothing with the solvers.
///
/// \code
///   #include <mapf/mapf.hpp>
///   mapf::Problem p = mapf::loadGridProblem("empty-8-8.map", "empty-8-8-random-1.scen", 10);
///   p.rules.objective = mapf::Objective::Makespan;
///   mapf::SolveResult r = mapf::solve(p, "cbsh", 10.0);
///   if (r.status == mapf::SolveStatus::Solved && mapf::validate(p, r.plan).valid)
///     mapf::writeJsonPlan("plan.json", p, r.plan);
/// \endcode
///
/// Large agents with shapes need the geometry module (<mapf/geometry/register.hpp>);
/// geometric scenes and OMPL roadmaps are in <mapf/roadmaps/roadmaps.hpp>.
/// docs/library.md walks through the whole API.

/// \namespace mapf
/// \brief The core library (mapf::core): model, solvers, validators and file formats.

#include <mapf/api/confirm.hpp>
#include <mapf/api/solve.hpp>
#include <mapf/api/validate.hpp>
#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/graphml.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/instance.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/io/plan_io.hpp>
#include <mapf/io/task_problem.hpp>
#include <mapf/model/graph.hpp>
#include <mapf/model/grid.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/model/rules.hpp>
#include <mapf/solvers/solver.hpp>
#include <mapf/util/deadline.hpp>
#include <mapf/util/input_error.hpp>
#include <mapf/validate/report.hpp>
#include <mapf/validate/report_format.hpp>
