// SPDX-License-Identifier: MIT
#include "report_json.hpp"

#include "swarmbot/experiment/json_record.hpp"

namespace swarmbot::fault_sweep {

json faults_json(const mock::FaultParams& f) {
    return json{{"camera_miss_probability", f.camera_miss_probability},
                {"accelerometer_noise_deg", f.accelerometer_noise_deg},
                {"proximity_noise", f.proximity_noise},
                {"gripper_failure_probability", f.gripper_failure_probability},
                {"frozen_robot", f.frozen_robot}};
}

json invariants_json(const InvariantCounts& c) {
    return json{{"ok", c.violations() == 0},
                {"violations", c.violations()},
                {"trials", c.trials},
                {"robot_ticks", c.robot_ticks},
                {"nonfinite_pose", c.nonfinite_pose},
                {"nonfinite_snapshot", c.nonfinite_snapshot},
                {"nonfinite_percepts", c.nonfinite_percepts},
                {"nonfinite_command", c.nonfinite_command},
                {"undefined_state", c.undefined_state},
                {"unended_trials", c.unended_trials},
                {"safe_stop_robot_ticks", c.safe_stop_ticks},
                {"refused_worlds", c.refused_worlds},
                {"first_violation", c.first_violation.empty() ? json(nullptr) : json(c.first_violation)}};
}

json trial_json(const ex::TrialRecord& r, const InvariantCounts& c) {
    json j = ex::trial_record_to_json(r);
    j["faults"] = faults_json(r.scenario.faults);
    j["invariant_violations"] = c.violations();
    return j;
}

}  // namespace swarmbot::fault_sweep
