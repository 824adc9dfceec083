#pragma once
/// The stage map of an assembled gait: stage i is knot i with the forces of
/// interval i; a foothold couples the stages of its contact run (and the
/// knot after it); any variable the layout does not place couples all.

#include "kleg/core/nlp/stage_map.h"
#include "kleg/core/model/layout.h"

namespace kleg {

StageMap stageMapOf(const Layout& layout, int variable_count);

}  // namespace kleg
