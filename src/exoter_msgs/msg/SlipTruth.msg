# The simulation's true slip and ground under the rover (ground_truth/slip), for evaluation and
# plots only: no onboard node reads it. Published by exoter_sim_node every control period.
std_msgs/Header header          # stamp = the simulation time
int32 terrain_id                # the terrain under base_link (config/terrains.yaml)
float64 slope_deg               # the ground's slope under base_link along the course, deg, uphill positive
float64 body_speed_mps          # base_link's true velocity along its own x axis, m/s
float64 wheel_speed_mps         # the wheels' mean rim speed r * omega relative to the body, m/s
bool legs_walking               # a walking joint moves (wheel walking): Eq. 1 does not apply
float64 sigma                   # Eq. 1 with the true body speed: 1 - body_speed / wheel_speed, 1 (NaN when the wheels barely roll or the legs walk)
float64 sigma_steady            # the steady normal-driving slip of this terrain and slope from the BLM table (nd_slip): what the estimator estimates, 1 (NaN outside the table)
