# %% [markdown]
# # A hybrid run, from Python
# Runs the README's task (a UR5e sliding a cylinder on a plane under hybrid force/motion
# control), reads its log and plots the normal force against its reference and the path error,
# with the phases shaded. Cells are marked `# %%` (open it as a notebook in Jupyter or VS Code,
# or run it as a script):
#
#     PYTHONPATH=build/python python3 examples/python/plot_run.py [OUT.png]

# %%
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only; drop this line in a notebook
import matplotlib.pyplot as plt
import numpy

import taskframe

source = pathlib.Path(__file__).resolve().parents[2]
task = source / "tasks" / "cylinder_slide.yaml"

# %% The run: the same as `taskframe run`; the summary comes back as a dict.
summary = taskframe.run(task, out="out/cylinder-slide-python")
print("every expectation held:", summary["ok"], "| phases:", [p["name"] for p in summary["phases"]])
log = taskframe.read_log("out/cylinder-slide-python")
t = log["t"]

# %% The robot model, in this process: M(q) at the run's last joint positions.
robot = taskframe.Robot(source / "tasks" / "robots" / "ur5e.yaml")
q_end = numpy.array([log[f"q{j + 1}"][-1] for j in range(robot.dof)])
print("M(q_end) diagonal [kg m^2]:", numpy.round(numpy.diag(robot.mass_matrix(q_end)), 4))

# %% Plot: f_z and its reference, the path error; phases shaded.
fig, (force, path) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
force.plot(t, log["f_z"], label="f_z")
force.plot(t, log["f_z_ref"], "--", label="f_z reference")
force.set_ylabel("N")
force.legend()
path.plot(t, 1e3 * log["path_error"])
path.set_ylabel("path error [mm]")
path.set_xlabel("t [s]")
phase = log["phase"]
starts = [0] + [i for i in range(1, len(phase)) if phase[i] != phase[i - 1]] + [len(phase) - 1]
for k, (a, b) in enumerate(zip(starts[:-1], starts[1:])):
    for axes in (force, path):
        axes.axvspan(t[a], t[b], alpha=0.08 * (k % 2 + 1), color="gray")
    force.text(t[a], force.get_ylim()[1], phase[a], va="top", fontsize=8)
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "out/cylinder-slide-python/plot.png"
fig.savefig(out, dpi=100)
print("wrote", out)
