# One control tick as the slip estimator took it (exoter_slip_estimator/tick): the planner's
# active mode, the visual-odometry updates the estimator's synchronizer filed under this tick and
# the estimates it made of them, published once the tick is processed. A node in lockstep behind
# the estimator (the mode selector with `lockstep`) takes the tick from this one message, so
# both nodes agree on which tick an update belongs to whatever order DDS delivered the topics
# in, and feed it to their core as an in-process run does (exoter_core.evaluation.traverse).

std_msgs/Header header               # stamp = the tick processed (its /joint_states stamp)
string active_mode                   # the planner's active mode at that tick (its GaitState): normal_driving | wheel_walking | stop
SlipEstimate[] estimates             # the estimates of this tick, as published on exoter_slip_estimator/estimate, in that order
nav_msgs/Odometry[] visual_odometry  # the visual-odometry updates taken at this tick (stamped with their capture), oldest first
