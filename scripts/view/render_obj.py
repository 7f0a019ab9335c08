"""Render an OBJ (one colour per group, e.g. the corner solution's owner edges) from several
directions into one PNG (matplotlib). usage: render_obj.py MESH.obj OUT.png [ELEV,AZIM ...]"""
import sys, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
import numpy as np

path, out = sys.argv[1], sys.argv[2]
views = [(30, -60), (60, 45), (15, 150)] if len(sys.argv) < 4 else [tuple(map(float, v.split(','))) for v in sys.argv[3:]]
V, F, G = [], [], []
group = 'none'
for line in open(path):
    p = line.split()
    if not p: continue
    if p[0] == 'v': V.append(list(map(float, p[1:4])))
    elif p[0] in ('g', 'o'): group = p[1] if len(p) > 1 else 'none'
    elif p[0] == 'f':
        F.append([int(x.split('/')[0]) - 1 for x in p[1:]]); G.append(group)
V = np.array(V)
groups = sorted(set(G))
cmap = plt.get_cmap('tab10')
col = {g: cmap(i % 10) for i, g in enumerate(groups)}
fig = plt.figure(figsize=(6 * len(views), 6))
lo, hi = V.min(0), V.max(0); c = (lo + hi) / 2; r = (hi - lo).max() / 2
light = np.array([0.3, 0.5, 0.8]); light /= np.linalg.norm(light)
for k, (el, az) in enumerate(views):
    ax = fig.add_subplot(1, len(views), k + 1, projection='3d')
    polys, cols = [], []
    for f, g in zip(F, G):
        P = V[f]; n = np.cross(P[1] - P[0], P[2] - P[0]); nn = np.linalg.norm(n)
        shade = 0.55 + 0.45 * abs(n @ light / nn) if nn > 0 else 1
        polys.append(P); cols.append(tuple(np.array(col[g][:3]) * shade) + (0.95,))
    ax.add_collection3d(Poly3DCollection(polys, facecolors=cols, edgecolors='k', linewidths=0.3))
    ax.set_xlim(c[0] - r, c[0] + r); ax.set_ylim(c[1] - r, c[1] + r); ax.set_zlim(c[2] - r, c[2] + r)
    ax.view_init(el, az); ax.set_xlabel('x'); ax.set_ylabel('y'); ax.set_zlabel('z')
    ax.set_title(f'elev {el:.0f} azim {az:.0f}')
fig.tight_layout(); fig.savefig(out, dpi=70)
