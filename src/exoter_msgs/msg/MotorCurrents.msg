# Motor currents of the drives (/motor_currents). The arrays are parallel: one entry per
# drive, in the order of name.

std_msgs/Header header        # stamp = the simulation time of the currents
string[] name                 # the drives, named as their joints in /joint_states
float64[] current_a           # motor current of each drive, I = |tau| / (G e k), A
float64[] charge_as           # charge integrated since the start, A s
float64 total_current_a       # sum over the drives, A
float64 total_charge_as       # sum over the drives, A s
