"""A PX4-like horizontal velocity loop for the simulated vehicle (off unless a test sets one).

The simulated PX4 otherwise flies its trajectory exactly: the vehicle IS the setpoint. On PX4
9ececfd SIH it is not: PX4's velocity controller (``MulticopterPositionControl``: acceleration =
trajectory feed-forward + MPC_XY_VEL_P_ACC x velocity error + the integral of MPC_XY_VEL_I_ACC x
velocity error) flies a vehicle with drag (SIH: about 0.75 m/s^2 per m/s, from the integral of
1.3-1.7 m/s^2 held at 2 m/s on the demo's 16 m row, s20 m1). On a long leg the integral winds up
to hold that drag; in a turn the speed, and the drag with it, fall within a second while the
integral follows only at the loop's pace (P / I = 4.5 s), so it pushes the vehicle on along the
old leg: 0.15-1.02 m past the first turn's line in s20, 0.77-1.31 m past the set-back line in
s21 (docs/px4_mission_mode.md, session 21). With this loop the simulated vehicle does the same:
the setpoint velocity the sim's guidance asks for is the loop's input, the vehicle's velocity its
output. Pure arithmetic, stepped by ``PhysicsMixin._physics``.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class VelocityLoop:
    """PX4's horizontal velocity PI loop with its trajectory feed-forward, on a vehicle with
    linear drag. ``setpoint``: the last velocity asked for (the guidance accelerates from it, as
    PX4's trajectory generator does from its own state, not from the vehicle's velocity)."""

    p_gain: float = 1.8          # MPC_XY_VEL_P_ACC (PX4 9ececfd default)
    i_gain: float = 0.4          # MPC_XY_VEL_I_ACC
    drag_per_m_s: float = 0.75   # SIH's drag as the s20 m1 integral held it
    integral: list[float] = field(default_factory=lambda: [0.0, 0.0])
    velocity: list[float] = field(default_factory=lambda: [0.0, 0.0])
    setpoint: list[float] = field(default_factory=lambda: [0.0, 0.0])

    def __post_init__(self) -> None:
        for name in ("p_gain", "i_gain", "drag_per_m_s"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"velocity loop {name} {getattr(self, name)}: must be >= 0")

    def reset(self) -> None:
        """On the ground: no integral, no motion."""
        self.integral, self.velocity, self.setpoint = [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]

    def step(self, want: tuple[float, float], dt: float) -> tuple[float, float]:
        """The vehicle's horizontal velocity after ``dt`` with the setpoint velocity ``want``."""
        if dt <= 0:
            return self.velocity[0], self.velocity[1]
        for i in range(2):
            feed_forward = (want[i] - self.setpoint[i]) / dt
            error = want[i] - self.velocity[i]
            acc = feed_forward + self.p_gain * error + self.integral[i] - self.drag_per_m_s * self.velocity[i]
            self.integral[i] += self.i_gain * error * dt
            self.velocity[i] += acc * dt
            self.setpoint[i] = want[i]
        return self.velocity[0], self.velocity[1]
