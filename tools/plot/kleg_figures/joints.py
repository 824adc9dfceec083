"""joints.png: each leg's joint angles, speeds and torques against their
limits (a plan of a robot read from its URDF, solution.json `joints`)."""

import numpy as np

from .output import keep_left_labels_in, leg_color, margins, new_figure
from .timeline import shade_flight, time_axis

JOINT_COLORS = ("#2c6fbb", "#c0392b", "#27864a", "#8e44ad", "#d35400", "#16a085")
LIMIT_STYLE = {"color": "k", "ls": ":", "lw": 1.2}
ROWS = (("q", "angle in range"), ("dq", "|speed| / limit"), ("tau", "|torque| / effort"))
LEGS_PER_ROW = 4


def limit_array(values, n):
    """A limit list of solution.json as floats, NaN where it is null (none)."""
    if values is None:
        return np.full(n, np.nan)
    return np.array([np.nan if v is None else float(v) for v in values])


class JointPlan:
    """solution.json `joints` as arrays, and which joints make each leg."""

    def __init__(self, doc, legs):
        self.names = list(doc["names"])
        n = len(self.names)
        self.q = np.asarray(doc["q"], float).reshape(-1, n)
        self.dq = np.asarray(doc["dq"], float).reshape(-1, n)
        self.tau = np.asarray(doc["tau"], float).reshape(-1, n)
        self.lower = limit_array(doc.get("lower"), n)
        self.upper = limit_array(doc.get("upper"), n)
        self.velocity = limit_array(doc.get("velocity"), n)
        self.effort = limit_array(doc.get("effort"), n)
        self.checks = doc.get("checks") or {}
        self.legs = list(legs)
        self.leg_joints = self.joints_by_leg(doc.get("leg"), legs)

    def joints_by_leg(self, leg_of, legs):
        """Per leg, the indices of its joints: from `leg` (the name of the leg
        each joint moves, null for another limb's) when the solution has it,
        else by the leg's name as the joint name's prefix (FL_hip_joint)."""
        if leg_of is not None:
            return [[j for j, leg in enumerate(leg_of) if leg == name] for name in legs]
        return [[j for j, name in enumerate(self.names)
                 if name.startswith(leg) and not name[len(leg):len(leg) + 1].isalnum()]
                for leg in legs]

    def shared_roles(self):
        """The joints' names with their leg's name taken off (hip_joint), when
        every leg's joints have the same ones in the same order; else None."""
        roles = None
        for leg, members in zip(self.legs, self.leg_joints):
            names = [self.names[j][len(leg):].lstrip("_") if self.names[j].startswith(leg) else None
                     for j in members]
            if not names or None in names or (roles is not None and names != roles):
                return None
            roles = names
        return roles

    def usage(self, row):
        """Per knot (q, dq) or interval (tau) and joint: where the value lies
        against its limits — (q − lower)/(upper − lower) for the angle (0 and 1
        are the limits), |v|/limit for speed and torque (1 is the limit)."""
        if row == "q":
            return (self.q - self.lower) / (self.upper - self.lower)
        value, limit = (self.dq, self.velocity) if row == "dq" else (self.tau, self.effort)
        return np.abs(value) / limit


def figure_joints(plan, writer):
    """Only for a plan with `joints`."""
    if plan.joints is None:
        return
    joints = JointPlan(plan.joints, plan.legs)
    roles = joints.shared_roles()
    blocks = -(-plan.k // LEGS_PER_ROW)
    cols = -(-plan.k // blocks)  # six legs in two rows of three, not four and two
    # [in]: the title's two lines take 0.75; below, the time axis and one
    # legend of the joints' roles, or under every leg its joints' names.
    legend_room = 0.6 if roles else 0.95
    height = 1.7 + (2.8 + legend_room) * blocks
    fig = new_figure(size=(12.0, height))
    outer = fig.add_gridspec(blocks, 1, **margins(top=1.0 - 0.75 / height, bottom=(0.55 + legend_room) / height,
                                                  hspace=0.3 if roles else 0.75))
    grids = [outer[b].subgridspec(3, cols, hspace=0.25, wspace=0.2) for b in range(blocks)]
    first = None
    for leg in range(plan.k):
        block, col = divmod(leg, cols)
        members = joints.leg_joints[leg]
        for r, (row, label) in enumerate(ROWS):
            ax = fig.add_subplot(grids[block][r, col], sharex=first)
            first = first or ax
            draw_usage(ax, plan, joints, row, members)
            if col == 0:
                ax.set_ylabel(label, fontsize=10.5)
            else:
                ax.tick_params(labelleft=False)
            bottom = r == 2 and (block == blocks - 1 or leg + cols >= plan.k)
            time_axis(ax, plan, label=bottom)
            ax.tick_params(labelbottom=bottom or (r == 2 and not roles))
            if r == 0:
                ax.set_title(plan.legs[leg], loc="left", fontweight="bold", color=leg_color(leg))
            if r == 2 and not roles:
                handles = [line for line in ax.get_lines() if line.get_gid() == "joint"]
                ax.legend(handles, [h.get_label() for h in handles], loc="upper left",
                          bbox_to_anchor=(0.0, -0.5 if bottom else -0.25), fontsize=9, frameon=False,
                          borderaxespad=0.0, handlelength=1.5)
    if roles:
        # Every leg's joints play the same roles in the same order: one key.
        handles = [line for line in first.get_lines() if line.get_gid() == "joint"]
        fig.legend(handles, roles, loc="lower center", ncol=len(roles), bbox_to_anchor=(0.5, 0.08 / height),
                   frameon=False, borderaxespad=0.0, title="each leg's joint")
    fig.suptitle(f"Joints against their limits — {plan.title}{worst_line(joints)}", fontsize=13)
    keep_left_labels_in(fig)
    writer.save(fig, "joints.png")


# The unit of each joint check in solution.json's joints.checks.
CHECK_UNITS = {"position": "rad", "velocity": "rad/s", "torque": "N m"}


def worst_line(joints):
    """The suptitle's second line, from the checks kleg made (`checks`): the
    first limit exceeded (torque, then velocity, then position), else the
    largest torque against its effort limit."""
    checks = joints.checks
    found = [(what, checks[what]) for what in ("torque", "velocity", "position") if checks.get(what)]
    if not found:
        return ""
    exceeded = [entry for entry in found if entry[1]["exceeded"]]
    what, check = (exceeded or found)[0]
    where = "beyond its limit" if check["exceeded"] else f"largest {what}, within its limit"
    unit = CHECK_UNITS[what]
    return (f"\n{where}: {check['joint']} {what} {check['value']:.3g} {unit} "
            f"(limit {check['limit']:.3g} {unit}) at t = {check['time']:.2f} s")


def draw_usage(ax, plan, joints, row, members):
    shade_flight(ax, plan, label=False)
    use = joints.usage(row)
    for n, j in enumerate(members):
        color = JOINT_COLORS[n % len(JOINT_COLORS)]
        if row == "tau":
            ax.stairs(use[:, j], plan.t[:len(use) + 1], color=color, lw=1.3, baseline=None,
                      label=joints.names[j], gid="joint_line")
            ax.plot([], [], color=color, label=joints.names[j], gid="joint")
        else:
            ax.plot(plan.t[:len(use)], use[:, j], color=color, lw=1.3, label=joints.names[j], gid="joint")
    limits = (0.0, 1.0) if row == "q" else (1.0,)
    for value in limits:
        ax.axhline(value, gid="limit", **LIMIT_STYLE)
    shown = use[:, members] if members else np.zeros((1, 1))
    finite = shown[np.isfinite(shown)]
    hi = max(1.12, float(finite.max()) * 1.06 if finite.size else 1.12)
    lo = min(-0.12, float(finite.min()) * 1.06) if row == "q" and finite.size else (-0.12 if row == "q" else 0.0)
    ax.set_ylim(lo, hi)
