// Umbrella header: includes every public header of tempo. It is also the root from which
// tools/amalgamate generates single_include/tempo/tempo.hpp, so it must list headers only.
#pragma once

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"

#include "tempo/timing/interval.hpp"
#include "tempo/timing/region.hpp"
#include "tempo/timing/timing_space.hpp"

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/composition_table.hpp"
#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/point_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/allen/relation_of.hpp"
#include "tempo/allen/relation_set.hpp"
#include "tempo/allen/tabled_algebra.hpp"

#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/givens.hpp"
#include "tempo/qp/kkt.hpp"
#include "tempo/qp/problem.hpp"
#include "tempo/qp/qp_concepts.hpp"

#include "tempo/stats/em.hpp"
#include "tempo/stats/gaussian.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/stats/most_likely.hpp"
#include "tempo/stats/stats_concepts.hpp"

#include "tempo/search/assignment.hpp"
#include "tempo/search/assignment_list.hpp"
#include "tempo/search/assignment_problem.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/backward_checking.hpp"
#include "tempo/search/pair_index.hpp"
#include "tempo/search/ranked_assignments.hpp"
#include "tempo/search/reference_dpll.hpp"
#include "tempo/search/scorers.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/search_options.hpp"
#include "tempo/search/triangle_bound.hpp"

#include "tempo/task/action_set.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/pair_statistics.hpp"
#include "tempo/task/relation_assessment.hpp"
#include "tempo/task/subtasks.hpp"
#include "tempo/task/task_model.hpp"
#include "tempo/task/timing_models.hpp"

#include "tempo/io/bimacs.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/io/model_json.hpp"

#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/synth/random_task.hpp"
#include "tempo/synth/task_model.hpp"
