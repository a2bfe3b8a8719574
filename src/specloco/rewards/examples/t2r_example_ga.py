# HAND-WRITTEN EXAMPLE — not produced by a language model.
#
# A Text2Reward-style reward for the gait-agnostic setting, written by the specloco developers to show
# the accepted format and to serve tests and the offline demo. It is shaped after the kind of code the
# paper's Text2Reward baseline produced (exponential tracking kernels, an uprightness term, small
# penalties and a termination cost) but is our own code and was not tuned.
#
# Format: one function compute_dense_reward(ctx) -> reward or (reward, {name: term}); `jnp` is given;
# ctx fields are the signal-registry names plus dt, done and gait_mode. Check with
#   specloco reward check src/specloco/rewards/examples/t2r_example_ga.py


def compute_dense_reward(ctx):
    """Track the planar velocity command and yaw rate; stay upright and high; move smoothly."""
    lin_err = jnp.square(ctx.vx_cmd - ctx.vx) + jnp.square(ctx.vy_cmd - ctx.vy)
    track_lin = jnp.exp(-lin_err / 0.25)
    track_yaw = jnp.exp(-jnp.square(ctx.wz_cmd - ctx.wz) / 0.25)
    upright = jnp.exp(-jnp.square(ctx.tilt) / 0.05)
    low_body = jnp.maximum(0.18 - ctx.base_height, 0.0)
    effort = ctx.power / 500.0
    smooth = ctx.action_rate
    reward = (
        1.5 * track_lin
        + 1.0 * track_yaw
        + 0.3 * upright
        - 2.0 * low_body
        - 0.02 * effort
        - 0.01 * smooth
        - 1.0 * ctx.done
    )
    return reward, {"track_lin": track_lin, "track_yaw": track_yaw, "upright": upright, "effort": effort}
