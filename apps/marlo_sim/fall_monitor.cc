#include "apps/marlo_sim/fall_monitor.h"

#include "plants/simbody/marlo_multibody.h"

namespace marlo::sim {

systems::Monitor MakeFallMonitor(const systems::Diagram& diagram, const systems::System& plant,
                                 plants::Terrain terrain, FallCriteria criteria,
                                 std::shared_ptr<FallRecord> record) {
  const systems::OutputPort& ground_truth = plant.GetOutputPort("ground_truth");
  return [&diagram, &plant, &ground_truth, terrain = std::move(terrain), criteria,
          record = std::move(record)](const systems::Context& root) {
    const systems::Context& context = diagram.GetSubsystemContext(plant, root);
    const auto& truth = ground_truth.Eval<plants::MarloGroundTruth>(context);
    const Eigen::Vector3d& torso = truth.pose.torso_position;
    const double height = torso.z() - terrain.Height(torso.x(), torso.y());
    const auto fall = DetectFall(height, truth.pose.torso_orientation, criteria);
    if (!fall) return systems::MonitorStatus::Continue();
    if (record) {
      record->fell = true;
      record->time = root.get_time();
      record->reason = *fall;
    }
    return systems::MonitorStatus::Stop("fall: " + *fall);
  };
}

}  // namespace marlo::sim
