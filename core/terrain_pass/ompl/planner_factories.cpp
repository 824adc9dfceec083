#include "kleg/core/terrain_pass/ompl/planner_factories.h"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>

#include <functional>
#include <utility>

namespace kleg {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
std::pair<std::string, PlannerFactory> entry(const char* name) {
  return {name, [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si); }};
}

/// BIT* and ABIT* search k nearest neighbours by default, a variant OMPL wants
/// named with a leading k (it renames it with a warning otherwise).
template <class P>
std::pair<std::string, PlannerFactory> kNearestEntry(const char* name, const char* ompl_name) {
  const std::string own(ompl_name);
  return {name, [own](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si, own); }};
}

const std::vector<std::pair<std::string, PlannerFactory>>& planners() {
  static const std::vector<std::pair<std::string, PlannerFactory>> list = {
      entry<og::RRTConnect>("RRTConnect"), entry<og::RRT>("RRT"),
      entry<og::RRTstar>("RRTstar"),       entry<og::InformedRRTstar>("InformedRRTstar"),
      entry<og::RRTsharp>("RRTsharp"),     entry<og::BiTRRT>("BiTRRT"),
      entry<og::TRRT>("TRRT"),             entry<og::LazyRRT>("LazyRRT"),
      entry<og::PRM>("PRM"),               entry<og::PRMstar>("PRMstar"),
      entry<og::LazyPRM>("LazyPRM"),       entry<og::LazyPRMstar>("LazyPRMstar"),
      entry<og::KPIECE1>("KPIECE1"),       entry<og::BKPIECE1>("BKPIECE1"),
      entry<og::LBKPIECE1>("LBKPIECE1"),   entry<og::EST>("EST"),
      entry<og::BiEST>("BiEST"),           entry<og::SBL>("SBL"),
      kNearestEntry<og::BITstar>("BITstar", "kBITstar"), kNearestEntry<og::ABITstar>("ABITstar", "kABITstar"),
      entry<og::FMT>("FMT"),               entry<og::BFMT>("BFMT"),
  };
  return list;
}

}  // namespace

ompl::base::PlannerPtr makePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& space) {
  for (const auto& [known, factory] : planners())
    if (known == name) return factory(space);
  return nullptr;
}

}  // namespace kleg
