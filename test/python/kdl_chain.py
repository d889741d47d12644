"""A PyKDL chain of a URDF (Debian's python3-pykdl has no URDF parser),
for test/python and bench/python_bench.py."""
import xml.etree.ElementTree as ET


def kdl_chain(urdf, base, tip, with_names=False):
    """A PyKDL chain from ``base`` to ``tip`` of a URDF, built as
    kdl_parser builds it (joint frame = parent-to-joint origin)."""
    import PyKDL as kdl
    joints = {j.find('child').get('link'): j
              for j in ET.parse(urdf).getroot().findall('joint')}
    path = []
    link = tip
    while link != base:
        j = joints[link]
        path.append(j)
        link = j.find('parent').get('link')
    chain = kdl.Chain()
    for j in reversed(path):
        o = j.find('origin')
        xyz = [float(v) for v in (o.get('xyz', '0 0 0') if o is not None
                                  else '0 0 0').split()]
        rpy = [float(v) for v in (o.get('rpy', '0 0 0') if o is not None
                                  else '0 0 0').split()]
        frame = kdl.Frame(kdl.Rotation.RPY(*rpy), kdl.Vector(*xyz))
        kind = j.get('type')
        if kind in ('revolute', 'continuous', 'prismatic'):
            a = j.find('axis')
            axis = kdl.Vector(*[float(v) for v in (
                a.get('xyz') if a is not None else '1 0 0').split()])
            joint = kdl.Joint(j.get('name'), frame.p, frame.M * axis,
                              kdl.Joint.RotAxis if kind != 'prismatic'
                              else kdl.Joint.TransAxis)
        else:
            joint = kdl.Joint(j.get('name'), kdl.Joint.Fixed)
        chain.addSegment(kdl.Segment(j.find('child').get('link'), joint,
                                     frame))
    if with_names:
        return chain, [j.get('name') for j in reversed(path)
                       if j.get('type') != 'fixed']
    return chain


def kdl_forward(chain, q, qd, coords, order):
    """PyKDL's pose (3 x 4), Jacobian (6 x n, rows [angular; linear],
    columns in ILK's coordinate order) and twist [angular; linear] of the
    chain's tip at each configuration q[k] (rates qd[k]); coords: the ILK
    coordinate of each chain joint, order: their ascending permutation."""
    import numpy as np
    import PyKDL as kdl
    n = len(coords)
    fk = kdl.ChainFkSolverPos_recursive(chain)
    jac = kdl.ChainJntToJacSolver(chain)
    vel = kdl.ChainFkSolverVel_recursive(chain)
    qa, frame, JK = kdl.JntArray(n), kdl.Frame(), kdl.Jacobian(n)
    qv, fv = kdl.JntArrayVel(n), kdl.FrameVel()
    for k in range(len(q)):
        for i, c in enumerate(coords):
            qa[i] = q[k, c]
            qv.q[i] = q[k, c]
            qv.qdot[i] = qd[k, c]
        fk.JntToCart(qa, frame)
        jac.JntToJac(qa, JK)
        vel.JntToCart(qv, fv)
        Tk = np.array([[frame.M[r, c] for c in range(3)] + [frame.p[r]]
                       for r in range(3)])
        Jk = np.array([[JK[r, c] for c in range(n)] for r in range(6)])
        Jk = np.vstack([Jk[3:], Jk[:3]])[:, order]
        tw = fv.GetTwist()
        Vk = np.array([tw.rot[i] for i in range(3)] +
                      [tw.vel[i] for i in range(3)])
        yield Tk, Jk, Vk
