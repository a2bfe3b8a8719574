# HAND-WRITTEN EXAMPLE — not produced by a language model.
#
# A Text2Reward-style reward for the gait-aware setting, written by the specloco developers to show the
# accepted format and to serve tests and the offline demo. Gait bands follow the paper's Text2Reward
# prompt (soft gates at 0.7 and 1.7 m/s on the commanded forward speed); the gait terms use the
# registry's contact-window statistics. Our own code; not tuned.
#
# Format: one function compute_dense_reward(ctx) -> reward or (reward, {name: term}); `jnp` is given;
# ctx fields are the signal-registry names plus dt, done and gait_mode. Check with
#   specloco reward check src/specloco/rewards/examples/t2r_example_mg.py

GATE_WIDTH = 0.12


def gate(x, edge):
    """Smooth step from 0 (x well below edge) to 1 (x well above edge)."""
    return jax_sigmoid((x - edge) / GATE_WIDTH)


def jax_sigmoid(z):
    return 1.0 / (1.0 + jnp.exp(-jnp.clip(z, -30.0, 30.0)))


def compute_dense_reward(ctx):
    """Track the command safely; reward the contact pattern of the active speed band."""
    speed = jnp.abs(ctx.vx_cmd)
    w_trot_up = gate(speed, 0.7)
    w_bound = gate(speed, 1.7)
    w_walk = 1.0 - w_trot_up
    w_trot = w_trot_up - w_bound

    err = jnp.abs(ctx.vx_cmd - ctx.vx) / jnp.maximum(speed, 0.1) + jnp.abs(ctx.vy_cmd - ctx.vy) + jnp.abs(ctx.wz_cmd - ctx.wz)
    track = 3.0 / (1.0 + 2.0 * err)

    walk_pattern = 0.5 * ctx.p_3plus + 0.5 * (1.0 - ctx.p_flight)
    trot_pattern = 0.5 * ctx.p_diag2 + 0.5 * (1.0 - ctx.diag_sync_error)
    bound_pattern = 0.5 * (ctx.p_front_pair + ctx.p_hind_pair) + 0.5 * (1.0 - 0.5 * (ctx.front_sync_error + ctx.hind_sync_error))
    pattern = w_walk * walk_pattern + w_trot * trot_pattern + w_bound * bound_pattern

    upright = jnp.exp(-jnp.square(ctx.tilt) / 0.05)
    height = jnp.exp(-jnp.square(ctx.base_height - 0.24) / 0.002)
    clearance = jnp.minimum(ctx.swing_clearance, 0.06) / 0.06
    penalties = 0.01 * ctx.action_rate + 0.0005 * ctx.power

    reward = track + 1.2 * pattern + 0.3 * upright + 0.2 * height + 0.1 * clearance - penalties - 5.0 * ctx.done
    return reward, {"track": track, "pattern": pattern, "upright": upright, "height": height}
