/* exoter_core.world._step_kernel's pybullet I/O in C: what one physics step reads from and sends to
 * Bullet (the wheels' link states, the drives' joint states, the soil's external forces, the
 * drives' velocity targets, the step itself), through Bullet's public C API instead of
 * pybullet's Python functions.
 *
 * The API is the one pybullet's own functions call (bullet3 examples/SharedMemory/
 * PhysicsClientC_API.h), on the physics client handle that pybullet gives a plugin of the
 * connected simulation (b3PluginContext.m_physClient: a client of the same physics server), so
 * the server runs the same commands with the same numbers as through pybullet; the functions
 * are looked up at run time in the pybullet module this process has loaded (dlopen
 * RTLD_NOLOAD + dlsym): the extension neither links against pybullet nor needs Bullet's
 * sources to build. _bullet_io.c declares the few types and constants of that API it uses,
 * those of pybullet 3.2.7 (requirements.txt pins it); CompiledStep.attach_bullet checks the
 * first reads against pybullet's own and falls back to pybullet's functions if they differ.
 */
#ifndef EXOTER_BULLET_IO_H
#define EXOTER_BULLET_IO_H

#define BIO_MAX_WHEELS 8
#define BIO_MAX_DRIVES 32
#define BIO_MAX_FORCES (2 * BIO_MAX_WHEELS)
#define BIO_MAX_ATTACHED 64 /* rovers attached at once in one process */

/* a wheel link's state: the URDF link frame's world position and orientation (xyzw) and the
 * link's world linear and angular velocity (getLinkStates rows [4], [5], [6], [7]) */
typedef struct {
    double position[3], orientation[4], velocity[3], angular_velocity[3];
} bio_link_t;

/* the rover as the I/O sees it */
typedef struct {
    void *client;                      /* the plugin's b3PhysicsClientHandle; NULL once the
                                          simulation has disconnected */
    int body;                          /* pybullet's body unique id */
    int n_wheels, n_drives;
    int wheel_link[BIO_MAX_WHEELS];    /* link index of each wheel */
    int joint[BIO_MAX_DRIVES];         /* joint index of each drive */
    int dof[BIO_MAX_DRIVES];           /* its velocity index (getJointInfo [4], uIndex) */
    double max_force[BIO_MAX_DRIVES];  /* the motor's force limit (the gear's) */
} bio_rover_t;

/* Resolve Bullet's C API in the loaded pybullet module at ``pybullet_path``; 0, or -1 with a
 * one-line reason in err. Idempotent. */
int bio_load_api(const char *pybullet_path, char *err, int err_len);

/* Register an attached rover (0, or -1 when BIO_MAX_ATTACHED are): its client is cleared when
 * its simulation disconnects (the plugin's exitPlugin). Unregister before freeing it. */
int bio_register(bio_rover_t *r);
void bio_unregister(bio_rover_t *r);

/* The client handle the last executePluginCommand of this plugin saw, then forgotten (NULL if
 * none): how the kernel receives the handle of its simulation's physics server. */
void *bio_take_pending_client(void);

/* One state request with link velocities and forward kinematics (as getLinkStates(..., 1, 1)):
 * the wheels' link states into links (may be NULL) and each drive's joint velocity and
 * applied motor torque (getJointStates [1], [3]) into velocity and motor_torque (may be NULL).
 * 0, or -1 with the reason in err. */
int bio_read_state(const bio_rover_t *r, int with_links, bio_link_t *links, double *velocity,
                   double *motor_torque, char *err, int err_len);

/* The external forces (world frame), in order: force[i] at position[i] on link link[i], each
 * as applyExternalForce(..., WORLD_FRAME); n may be 0 (nothing sent). */
int bio_apply_forces(const bio_rover_t *r, int n, const int *link, const double (*force)[3],
                     const double (*position)[3], char *err, int err_len);

/* Velocity control of every drive (as setJointMotorControlArray(VELOCITY_CONTROL,
 * targetVelocities, forces=max_force), velocity gain 1 as pybullet's default). */
int bio_velocity_targets(const bio_rover_t *r, const double *speed, char *err, int err_len);

/* One stepSimulation. */
int bio_step_simulation(const bio_rover_t *r, char *err, int err_len);

#endif
