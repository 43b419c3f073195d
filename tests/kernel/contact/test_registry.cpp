// The registry generated from the slot lists (kernel/contact/models.hpp): names, parameters, the
// combination and 2D rules with their exact messages (they are what a user reads), and the parsing of an
// interaction block from the models' declared parameters.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "kernel/contact/models.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/scenes/scene_common.hpp"

namespace demcal {
namespace {

using namespace contact;

TEST(Registry, ListsEveryModelOfEverySlotInListOrder) {
  EXPECT_EQ(known_models(Slot::Normal), "hertz, linear_spring_dashpot, hysteretic_linear_spring");
  EXPECT_EQ(known_models(Slot::Tangential), "mindlin, linear_spring_coulomb, mindlin_deresiewicz, coulomb");
  EXPECT_EQ(known_models(Slot::Adhesion), "none, constant, linear_cohesion, jkr, bonded, capillary");
  EXPECT_EQ(known_models(Slot::Rolling), "none, constant_torque, epsd");
  EXPECT_EQ(model_registry().size(), size_t(NormalModels::kSize + TangentialModels::kSize + AdhesionModels::kSize +
                                            RollingModels::kSize));
  EXPECT_EQ(describe(ModelChoice{}), "hertz mindlin none none");
  EXPECT_EQ(find_model(Slot::Adhesion, "jkr")->index, choice_of<adhesion::Jkr>().index);
  EXPECT_EQ(find_model(Slot::Normal, "herz"), nullptr);
}

TEST(Registry, AKeySharedByModelsIsOneDeclaration) {
  // Two models reading "friction" must read the same parameter (unit, default, range), not two copies.
  for (const auto& a : model_registry())
    for (const auto& b : model_registry())
      for (const ModelParameter* p : a.parameters)
        for (const ModelParameter* q : b.parameters)
          if (p->key == q->key) {
            EXPECT_EQ(p, q) << p->key << " in " << a.name << " and " << b.name;
          }
  std::set<std::string_view> keys;
  for (const ModelParameter* p : interaction_parameters()) EXPECT_TRUE(keys.insert(p->key).second) << p->key;
}

TEST(Registry, HistorySlicesAddUp) {
  for (const auto& row : model_registry()) EXPECT_GE(row.history_doubles, 0) << row.name;
  EXPECT_EQ(model_info(choice_of<tangential::MindlinDeresiewicz>()).history_doubles, 9);
  EXPECT_TRUE(model_info(choice_of<tangential::MindlinDeresiewicz>()).vector_law);
  EXPECT_FALSE(model_info(choice_of<adhesion::Bonded>()).vector_law);
}

TEST(Registry, RefusesHertzOnlyModelsWithALinearNormalModel) {
  EXPECT_EQ(invalid_combination_reason(combination<normal::Hertz, tangential::Mindlin, adhesion::Jkr>()), "");
  EXPECT_EQ(invalid_combination_reason(combination<normal::LinearSpringDashpot, tangential::Mindlin>()),
            "tangential 'mindlin' needs the Hertz contact radius: use normal 'hertz', not 'linear_spring_dashpot'");
  EXPECT_EQ(
      invalid_combination_reason(combination<normal::HystereticLinearSpring, tangential::Coulomb, adhesion::Jkr>()),
      "adhesion 'jkr' replaces the Hertz spring: use normal 'hertz', not 'hysteretic_linear_spring'");
  // The compile-time rule and the run-time rule agree on every combination.
  size_t valid = 0, all = 0;
  for_each_model<Slot::Normal>([&]<class N>() {
    for_each_model<Slot::Tangential>([&]<class T>() {
      for_each_model<Slot::Adhesion>([&]<class A>() {
        for_each_model<Slot::Rolling>([&]<class R>() {
          ++all;
          const bool compiled = valid_combination<N, T, A, R>();
          valid += compiled;
          EXPECT_EQ(compiled, invalid_combination_reason(combination<N, T, A, R>()).empty()) << describe(combination<N, T, A, R>());
        });
      });
    });
  });
  EXPECT_EQ(valid, valid_combinations().size());
  EXPECT_EQ(all, size_t(NormalModels::kSize * TangentialModels::kSize * AdhesionModels::kSize * RollingModels::kSize));
}

TEST(Registry, Refuses3dOnlyModelsOnDiscsNamingWhatDiscsTake) {
  const std::string takes =
      "2D discs take linear_spring_dashpot or hysteretic_linear_spring, linear_spring_coulomb or coulomb, none, "
      "constant or bonded, and any rolling model";
  EXPECT_EQ(invalid_in_2d_reason(ModelChoice{}), "normal model 'hertz' is 3D-only (Hertzian contact of spheres); " + takes);
  EXPECT_EQ(invalid_in_2d_reason(combination<normal::LinearSpringDashpot, tangential::LinearSpringCoulomb,
                                             adhesion::LinearCohesion>()),
            "adhesion model 'linear_cohesion' is 3D-only (the contact area of spheres); " + takes);
  EXPECT_EQ(invalid_in_2d_reason(combination<normal::LinearSpringDashpot, tangential::Coulomb, adhesion::Capillary>()),
            "adhesion model 'capillary' is 3D-only (a liquid bridge between spheres; no plane law is derived); " + takes);
  EXPECT_EQ(invalid_in_2d_reason(combination<normal::LinearSpringDashpot, tangential::Coulomb, adhesion::Bonded,
                                             rolling::Epsd>()),
            "");
}

nlohmann::json scene_with(const nlohmann::json& interaction) {
  nlohmann::json in = interaction;
  in["between"] = {"soil", "soil"};
  return {{"materials", {{"soil", {{"density", 2600}, {"young", 5e7}, {"poisson", 0.3}}}}}, {"interactions", {in}}};
}

TEST(Registry, ParsesAnInteractionBlockFromTheDeclaredParameters) {
  JsonReader r("scene.json");
  const nlohmann::json root = scene_with({{"friction", 0.3}, {"surface_energy", 0.02}, {"bond_gap", 1e-5}});
  MaterialTable table;
  read_materials(r, root, table);
  read_interactions(r, root, table);
  ASSERT_TRUE(r.ok());
  const Interaction& in = table.interaction(0, 0);
  EXPECT_EQ(in[param::friction], 0.3);
  EXPECT_EQ(in[param::surface_energy], 0.02);
  EXPECT_EQ(in[param::bond_gap], 1e-5);
  EXPECT_EQ(in[param::restitution], 0.5);            // the declared default
  EXPECT_EQ(in[param::tangential_stiffness_ratio], 2.0 / 7.0);
  EXPECT_FALSE(in.given(param::normal_stiffness));   // derived when absent
}

TEST(Registry, RefusesAnOutOfRangeOrMisspeltInteractionKey) {
  for (const auto& [block, message] : std::vector<std::pair<nlohmann::json, std::string>>{
           {{{"restitution", 0.0}}, "scene.json: /interactions/0/restitution: must be in [0.0001, 1], got 0"},
           {{{"bond_normal_stiffness", -1.0}}, "scene.json: /interactions/0/bond_normal_stiffness: must be > 0, got -1"},
           {{{"damping_ratio", 1.0}}, "scene.json: /interactions/0/damping_ratio: must be in [0, 1), got 1"}}) {
    JsonReader r("scene.json");
    MaterialTable table;
    const nlohmann::json root = scene_with(block);
    read_materials(r, root, table);
    read_interactions(r, root, table);
    try {
      r.throw_if_errors();
      ADD_FAILURE() << "accepted " << block.dump();
    } catch (const std::exception& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
  JsonReader r("scene.json");
  MaterialTable table;
  const nlohmann::json root = scene_with({{"frcition", 0.3}});
  read_materials(r, root, table);
  read_interactions(r, root, table);
  try {
    r.throw_if_errors();
    ADD_FAILURE() << "accepted a misspelt key";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find("scene.json: /interactions/0/frcition: unknown key 'frcition'; known: between, restitution, "), 0u)
        << what;
    for (const ModelParameter* p : interaction_parameters())
      EXPECT_NE(what.find(std::string(p->key)), std::string::npos) << p->key;
  }
}

}  // namespace
}  // namespace demcal
