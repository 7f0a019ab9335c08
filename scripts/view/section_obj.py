"""Plan/elevation sections of an OBJ mesh: the intersection with planes axis=value, as 2d lines.
usage: section_obj.py MESH.obj OUT.png z=7.3 z=7.1 x=5.3 ...  (needs python3 + matplotlib; a viewing aid,
not part of the build or the tests)"""
import sys, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
path, out, cuts = sys.argv[1], sys.argv[2], sys.argv[3:]
V, F, G = [], [], []; g = 'none'
for line in open(path):
    p = line.split()
    if not p: continue
    if p[0] == 'v': V.append(list(map(float, p[1:4])))
    elif p[0] == 'g': g = p[1]
    elif p[0] == 'f': F.append([int(x.split('/')[0]) - 1 for x in p[1:]]); G.append(g)
V = np.array(V); groups = sorted(set(G)); cmap = plt.get_cmap('tab10')
col = {gg: cmap(i % 10) for i, gg in enumerate(groups)}
fig, axes = plt.subplots(1, len(cuts), figsize=(6 * len(cuts), 6))
axes = np.atleast_1d(axes)
for ax, cut in zip(axes, cuts):
    a, val = cut.split('='); val = float(val); k = 'xyz'.index(a); o = [i for i in range(3) if i != k]
    for f, gg in zip(F, G):
        P = V[f]; d = P[:, k] - val; pts = []
        for i in range(3):
            j = (i + 1) % 3
            if (d[i] > 0) != (d[j] > 0):
                t = d[i] / (d[i] - d[j]); pts.append(P[i] + t * (P[j] - P[i]))
        if len(pts) == 2:
            ax.plot([pts[0][o[0]], pts[1][o[0]]], [pts[0][o[1]], pts[1][o[1]]], color=col[gg], lw=1.5)
    ax.set_aspect('equal'); ax.grid(True, lw=0.3); ax.set_title(f'section {cut}')
    ax.set_xlabel('xyz'[o[0]]); ax.set_ylabel('xyz'[o[1]])
handles = [plt.Line2D([], [], color=col[gg], label=gg) for gg in groups]
axes[0].legend(handles=handles, fontsize=8)
fig.tight_layout(); fig.savefig(out, dpi=70)
