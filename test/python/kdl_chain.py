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
