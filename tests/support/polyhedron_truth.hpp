#pragma once
// A test mesh as the truth gravity of a SimConfig (the sim tests' polyhedral bodies).
#include <gtest/gtest.h>

#include <memory>

#include "srpgnc/ground/polyhedron_model.hpp"
#include "srpgnc/sim/sim_config.hpp"
#include "test_meshes.hpp"

namespace srpgnc::test {

//! Builds the constant-density polyhedron of `mesh` with G rho V = mu and makes it c's truth
//! gravity. Fails the calling test when the mesh does not build.
inline void usePolyhedronTruth(sim::SimConfig& c, const TestMesh& mesh, double mu) {
  auto model = std::make_shared<ground::PolyhedronModel>();
  ASSERT_EQ(model->build(mesh.vertices, mesh.faces, mu).status, Status::kOk);
  c.truth.gravity = sim::GravityModel::kPolyhedron;
  c.truth.polyhedron = model;
}

}  // namespace srpgnc::test
