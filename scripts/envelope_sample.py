#!/usr/bin/env python3
"""Bounded random sampler of the cylinder task's envelope (issue 13), until the `taskframe sweep`
campaign command exists: N variants of tasks/cylinder_slide.yaml drawn with a fixed seed, run with
the controller's defaults (the task's `controller:` section is dropped), judged on the envelope
targets: f_z rms <= max(2 % |f_z|, 0.05 N), max <= max(10 % |f_z|, 0.3 N), path error <= 1 mm, contact never lost, tilt <= 0.1 deg.
A run refused before simulating (exit 2) is counted apart.

usage: envelope_sample.py TASKFRAME_EXE [--samples N] [--seed S] [--model-error]
  --model-error  also draw the controller's payload model off the plant's (mass x0.5..1.5)"""
import argparse, json, math, os, random, subprocess, sys, tempfile

import yaml

ap = argparse.ArgumentParser()
ap.add_argument('exe')
ap.add_argument('--samples', type=int, default=100)
ap.add_argument('--seed', type=int, default=1)
ap.add_argument('--model-error', action='store_true')
args = ap.parse_args()
src = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tasks', 'cylinder_slide.yaml')
base = yaml.safe_load(open(src))
base['robot'] = os.path.abspath(os.path.join(os.path.dirname(src), base['robot']))
rng = random.Random(args.seed)
log_uniform = lambda a, b: math.exp(rng.uniform(math.log(a), math.log(b)))
tmp = tempfile.mkdtemp(prefix='envelope-')
met = refused = 0
misses = []
for i in range(args.samples):
    d = yaml.safe_load(yaml.safe_dump(base))
    for k in ('expect', 'coupling', 'controller'):
        d.pop(k, None)
    fz = -round(log_uniform(1.0, 100.0), 2)
    d['constraints']['artificial']['f_z'] = fz
    p = d['scene']['payload']
    p.update(mass=round(log_uniform(0.05, 5.0), 3), radius=round(rng.uniform(0.01, 0.1), 4),
             height=round(rng.uniform(0.02, 0.25), 4))
    p['grasp'] = {'xyz': [0, 0, p['height'] / 2], 'rpy': [math.pi, 0, 0]}
    d['path']['speed'] = round(log_uniform(0.005, 0.25), 4)
    what = (f"f_z {fz}, mass {p['mass']}, radius {p['radius']}, height {p['height']}, "
            f"speed {d['path']['speed']}")
    if args.model_error:
        scale = round(rng.uniform(0.5, 1.5), 3)
        d.setdefault('controller', {})['model'] = {'payload': {'mass': round(p['mass'] * scale, 4)}}
        what += f", model payload mass x{scale}"
    f = os.path.join(tmp, f'v{i}.yaml')
    yaml.safe_dump(d, open(f, 'w'), sort_keys=False)
    try:
        r = subprocess.run([args.exe, 'run', f, '--json', '--quiet', '--no-report', '--out',
                            os.path.join(tmp, f'o{i}')], capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        misses.append(f'{what}: no answer in 120 s')
        continue
    if r.returncode == 2:
        refused += 1
        print(f'refused: {what}: {r.stderr.strip()}')
        continue
    try:
        s = json.loads(r.stdout)
    except ValueError:
        misses.append(f'{what}: exit {r.returncode}, no summary')
        continue
    fzs = (s.get('artificial') or {}).get('f_z') or {}
    c = s.get('contact') or {}
    why = []
    if not (fzs.get('rms_error') is not None and fzs['rms_error'] <= max(0.02 * abs(fz), 0.05)):
        why.append(f"f_z rms {fzs.get('rms_error')}")
    if not (s.get('path_error_max') is not None and s['path_error_max'] <= 1e-3):
        why.append(f"path {s.get('path_error_max')}")
    if c.get('lost_time') not in (0, 0.0):
        why.append(f"contact lost {c.get('lost_time')} s")
    if not (fzs.get('max_error') is not None and fzs['max_error'] <= max(0.1 * abs(fz), 0.3)):
        why.append(f"f_z max {fzs.get('max_error')}")
    if not (c.get('tilt_max') is not None and c['tilt_max'] <= math.radians(0.1)):
        why.append(f"tilt {c.get('tilt_max')} rad")
    if why:
        misses.append(f"{what}: " + ', '.join(why))
    else:
        met += 1
for m in misses:
    print('miss: ' + m)
ran = args.samples - refused
print(f'seed {args.seed}: {met} of {ran} runs met every target ({100.0 * met / max(ran, 1):.0f} %), '
      f'{refused} refused before simulating')
