/* The pybullet I/O of a physics step through Bullet's C API (see _bullet_io.h), and the
 * plugin entry points through which pybullet hands this extension a physics client handle.
 *
 * Declared below, from bullet3 3.2.7 (zlib licence) as pybullet 3.2.7 was built with it: the
 * handle types (PhysicsClientC_API.h), b3LinkState and the status and mode constants
 * (SharedMemoryPublic.h, SHARED_MEMORY_MAGIC_NUMBER 202010061) and the first member of
 * b3PluginContext (plugins/b3PluginContext.h). A different pybullet refuses the plugin (its
 * version check) or is caught by CompiledStep.attach_bullet's comparison with pybullet's own
 * reads.
 */
#define _GNU_SOURCE
#include "_bullet_io.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

typedef void *client_h;  /* b3PhysicsClientHandle */
typedef void *command_h; /* b3SharedMemoryCommandHandle */
typedef void *status_h;  /* b3SharedMemoryStatusHandle */

struct b3LinkState { /* SharedMemoryPublic.h */
    double m_worldPosition[3];
    double m_worldOrientation[4];
    double m_localInertialPosition[3];
    double m_localInertialOrientation[4];
    double m_worldLinkFramePosition[3];
    double m_worldLinkFrameOrientation[4];
    double m_worldLinearVelocity[3];
    double m_worldAngularVelocity[3];
    double m_worldAABBMin[3];
    double m_worldAABBMax[3];
};

struct b3PluginContext_head { /* b3PluginContext.h: its first member */
    client_h m_physClient;
};

#define SHARED_MEMORY_MAGIC_NUMBER 202010061
/* enum EnumSharedMemoryServerStatus */
#define CMD_CLIENT_COMMAND_COMPLETED 2
#define CMD_ACTUAL_STATE_UPDATE_COMPLETED 21
#define CMD_DESIRED_STATE_RECEIVED_COMPLETED 25
#define CMD_STEP_FORWARD_SIMULATION_COMPLETED 26
#define CONTROL_MODE_VELOCITY 0
#define EF_WORLD_FRAME 2

static struct {
    int loaded;
    status_h (*submit)(client_h, command_h);
    int (*status_type)(status_h);
    command_h (*state_init)(client_h, int);
    int (*state_link_velocity)(command_h, int);
    int (*state_kinematics)(command_h, int);
    int (*link_state)(client_h, status_h, int, struct b3LinkState *);
    int (*actual_state)(status_h, int *, int *, int *, int *, const double **, const double **,
                        const double **, const double **, const double **, const double **,
                        const double **, const double **);
    command_h (*force_init)(client_h);
    void (*force)(command_h, int, int, const double *, const double *, int);
    command_h (*control_init)(client_h, int, int);
    int (*control_velocity)(command_h, int, double);
    int (*control_kd)(command_h, int, double);
    int (*control_max_force)(command_h, int, double);
    command_h (*step_init)(client_h);
} api;

int bio_load_api(const char *pybullet_path, char *err, int err_len)
{
    if (api.loaded) return 0;
    void *lib = dlopen(pybullet_path, RTLD_NOW | RTLD_NOLOAD);
    if (!lib) {
        snprintf(err, err_len, "pybullet's library %s is not loaded in this process", pybullet_path);
        return -1;
    }
    struct { void **slot; const char *name; } want[] = {
        {(void **)&api.submit, "b3SubmitClientCommandAndWaitStatus"},
        {(void **)&api.status_type, "b3GetStatusType"},
        {(void **)&api.state_init, "b3RequestActualStateCommandInit"},
        {(void **)&api.state_link_velocity, "b3RequestActualStateCommandComputeLinkVelocity"},
        {(void **)&api.state_kinematics, "b3RequestActualStateCommandComputeForwardKinematics"},
        {(void **)&api.link_state, "b3GetLinkState"},
        {(void **)&api.actual_state, "b3GetStatusActualState2"},
        {(void **)&api.force_init, "b3ApplyExternalForceCommandInit"},
        {(void **)&api.force, "b3ApplyExternalForce"},
        {(void **)&api.control_init, "b3JointControlCommandInit2"},
        {(void **)&api.control_velocity, "b3JointControlSetDesiredVelocity"},
        {(void **)&api.control_kd, "b3JointControlSetKd"},
        {(void **)&api.control_max_force, "b3JointControlSetMaximumForce"},
        {(void **)&api.step_init, "b3InitStepSimulationCommand"},
    };
    for (size_t i = 0; i < sizeof(want) / sizeof(want[0]); i++) {
        *want[i].slot = dlsym(lib, want[i].name);
        if (!*want[i].slot) {
            snprintf(err, err_len, "pybullet's library has no %s", want[i].name);
            dlclose(lib);
            return -1;
        }
    }
    /* the handle stays open: the pybullet module outlives every kernel */
    api.loaded = 1;
    return 0;
}

/* -- the plugin (pybullet.loadPlugin(<this extension's file>, "_exoter_step")) --------------- */
static client_h pending_client;

int initPlugin_exoter_step(struct b3PluginContext_head *context)
{
    (void)context;
    return SHARED_MEMORY_MAGIC_NUMBER;
}

/* The rovers whose I/O uses a client handle: a disconnect destroys the physics server with
 * its plugin client, and Bullet calls exitPlugin with that handle first, so their handle is
 * cleared (a later read fails with a clear error instead of using freed memory). */
static bio_rover_t *attached[BIO_MAX_ATTACHED];

int bio_register(bio_rover_t *r)
{
    for (int i = 0; i < BIO_MAX_ATTACHED; i++)
        if (!attached[i]) {
            attached[i] = r;
            return 0;
        }
    return -1;
}

void bio_unregister(bio_rover_t *r)
{
    for (int i = 0; i < BIO_MAX_ATTACHED; i++)
        if (attached[i] == r) attached[i] = NULL;
}

void exitPlugin_exoter_step(struct b3PluginContext_head *context)
{
    for (int i = 0; i < BIO_MAX_ATTACHED; i++)
        if (attached[i] && attached[i]->client == context->m_physClient)
            attached[i]->client = NULL;
    if (pending_client == context->m_physClient) pending_client = NULL;
}

int executePluginCommand_exoter_step(struct b3PluginContext_head *context, const void *arguments)
{
    (void)arguments;
    pending_client = context->m_physClient;
    return 0;
}

void *bio_take_pending_client(void)
{
    client_h c = pending_client;
    pending_client = NULL;
    return c;
}

/* -- the I/O ---------------------------------------------------------------------------------- */
static int expect(status_h st, int type, const char *what, char *err, int err_len)
{
    int got = st ? api.status_type(st) : -1;
    if (got == type) return 0;
    snprintf(err, err_len, "Bullet refused %s (status %d)", what, got);
    return -1;
}

static int connected(const bio_rover_t *r, char *err, int err_len)
{
    if (r->client) return 0;
    snprintf(err, err_len, "the simulation's pybullet connection is closed");
    return -1;
}

int bio_read_state(const bio_rover_t *r, int with_links, bio_link_t *links, double *velocity,
                   double *motor_torque, char *err, int err_len)
{
    if (connected(r, err, err_len) < 0) return -1;
    command_h cmd = api.state_init(r->client, r->body);
    if (with_links) {
        api.state_link_velocity(cmd, 1);
        api.state_kinematics(cmd, 1);
    }
    status_h st = api.submit(r->client, cmd);
    if (expect(st, CMD_ACTUAL_STATE_UPDATE_COMPLETED, "the state request", err, err_len) < 0)
        return -1;
    if (links) {
        struct b3LinkState s;
        for (int k = 0; k < r->n_wheels; k++) {
            if (!api.link_state(r->client, st, r->wheel_link[k], &s)) {
                snprintf(err, err_len, "Bullet has no state of link %d", r->wheel_link[k]);
                return -1;
            }
            memcpy(links[k].position, s.m_worldLinkFramePosition, sizeof(links[k].position));
            memcpy(links[k].orientation, s.m_worldLinkFrameOrientation,
                   sizeof(links[k].orientation));
            memcpy(links[k].velocity, s.m_worldLinearVelocity, sizeof(links[k].velocity));
            memcpy(links[k].angular_velocity, s.m_worldAngularVelocity,
                   sizeof(links[k].angular_velocity));
        }
    }
    if (velocity || motor_torque) {
        int body, n_links, n_q, n_u;
        const double *root, *q, *qdot, *reaction, *inertial, *motor, *link_states, *link_vel;
        if (!api.actual_state(st, &body, &n_links, &n_q, &n_u, &root, &q, &qdot, &reaction,
                              &inertial, &motor, &link_states, &link_vel) || !qdot || !motor) {
            snprintf(err, err_len, "Bullet's state has no joint states");
            return -1;
        }
        for (int i = 0; i < r->n_drives; i++) {
            if (r->dof[i] < 0 || r->dof[i] >= n_u || r->joint[i] < 0 || r->joint[i] >= n_links) {
                snprintf(err, err_len, "drive %d: joint %d / velocity index %d not in the state "
                         "(%d joints, %d velocities)", i, r->joint[i], r->dof[i], n_links, n_u);
                return -1;
            }
        }
        for (int i = 0; i < r->n_drives; i++) { /* as b3GetJointState reads them */
            if (velocity) velocity[i] = qdot[r->dof[i]];
            if (motor_torque) motor_torque[i] = motor[r->joint[i]];
        }
    }
    return 0;
}

int bio_apply_forces(const bio_rover_t *r, int n, const int *link, const double (*force)[3],
                     const double (*position)[3], char *err, int err_len)
{
    /* One command per force, as pybullet sends them: Bullet 3.2.7's b3ApplyExternalForce
     * stores the i-th force of a command at [i + k] where the server reads [3 i + k]
     * (PhysicsClientC_API.cpp vs processApplyExternalForceCommand), so only a command's first
     * force arrives intact. */
    if (n > 0 && connected(r, err, err_len) < 0) return -1;
    for (int i = 0; i < n; i++) {
        command_h cmd = api.force_init(r->client);
        api.force(cmd, r->body, link[i], force[i], position[i], EF_WORLD_FRAME);
        if (expect(api.submit(r->client, cmd), CMD_CLIENT_COMMAND_COMPLETED,
                   "an external force", err, err_len) < 0)
            return -1;
    }
    return 0;
}

int bio_velocity_targets(const bio_rover_t *r, const double *speed, char *err, int err_len)
{
    if (connected(r, err, err_len) < 0) return -1;
    command_h cmd = api.control_init(r->client, r->body, CONTROL_MODE_VELOCITY);
    for (int i = 0; i < r->n_drives; i++) { /* pybullet's order for each joint */
        api.control_velocity(cmd, r->dof[i], speed[i]);
        api.control_kd(cmd, r->dof[i], 1.0);
        api.control_max_force(cmd, r->dof[i], r->max_force[i]);
    }
    return expect(api.submit(r->client, cmd), CMD_DESIRED_STATE_RECEIVED_COMPLETED,
                  "the velocity targets", err, err_len);
}

int bio_step_simulation(const bio_rover_t *r, char *err, int err_len)
{
    if (connected(r, err, err_len) < 0) return -1;
    return expect(api.submit(r->client, api.step_init(r->client)),
                  CMD_STEP_FORWARD_SIMULATION_COMPLETED, "stepSimulation", err, err_len);
}
