<!-- Malformed and unsupported MJCF: every error names file, line and column,
     and the element and attribute.
RUN: ilk-translate --import-mjcf %s --split-input-file --verify-diagnostics -o %t.discard
-->

<!-- Malformed XML is reported where the XML parser stops. -->
<mujoco>
  <worldbody>
<!-- expected-error @+1 {{malformed XML: Error reading end tag.}} -->
</mujoco>

// -----

<!-- A URDF file is not MJCF. -->
<!-- expected-error @+1 {{an MJCF file has one <mujoco> element at the top, not <robot>}} -->
<robot name="r"/>

// -----

<!-- expected-error @+1 {{model 'empty' has no bodies in a <worldbody>}} -->
<mujoco model="empty">
  <worldbody/>
</mujoco>

// -----

<mujoco>
  <!-- expected-error @+1 {{<compiler angle="grad">: expected 'degree' or 'radian'}} -->
  <compiler angle="grad"/>
  <worldbody><body><joint/></body></worldbody>
</mujoco>

// -----

<mujoco>
  <!-- expected-error @+1 {{<compiler eulerseq="xyw">: expected three of the letters x, y, z, X, Y, Z}} -->
  <compiler eulerseq="xyw"/>
  <worldbody><body><joint/></body></worldbody>
</mujoco>

// -----

<mujoco>
  <!-- expected-error @+1 {{attribute 'autolimits' of <compiler> is 'yes'; expected 'true' or 'false'}} -->
  <compiler autolimits="yes"/>
  <worldbody><body><joint/></body></worldbody>
</mujoco>

// -----

<mujoco>
  <!-- expected-error @+1 {{<compiler coordinate="global">: ILK reads local coordinates only (MuJoCo's default)}} -->
  <compiler coordinate="global"/>
  <worldbody><body><joint/></body></worldbody>
</mujoco>

// -----

<!-- With autolimits off (MuJoCo 2.2.2's default) a range needs 'limited'. -->
<mujoco>
  <compiler autolimits="false"/>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' has 'range' but not 'limited'; set <compiler autolimits="true"> or give 'limited' (MuJoCo 2.2.2, whose rules --mjcf-compat 2.2 applies, requires one of them)}} -->
      <joint name="j" range="-1 1"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <compiler autolimits="true"/>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' is limited to the range 1 -1; MuJoCo needs the lower limit below the upper}} -->
      <joint name="j" range="1 -1"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{attribute 'limited' of <joint> is 'maybe'; expected 'true' or 'false' or 'auto'}} -->
      <joint name="j" limited="maybe"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' is a ball joint: ILK has no ball joints yet (model it as three hinges with orthogonal axes)}} -->
      <joint name="j" type="ball"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint of body 'a' has type 'planar'; expected hinge, slide, ball or free}} -->
      <joint type="planar"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' has an axis shorter than 1e-7 (MuJoCo: "axis too small")}} -->
      <joint name="j" axis="0 0 0"/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- MuJoCo compares the squared norm with mjEPS = 1e-14: 1e-8 is too small. -->
<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' has an axis shorter than 1e-7 (MuJoCo: "axis too small")}} -->
      <joint name="j" axis="0 1e-8 0"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' has ref="0.5": ILK's joint positions are MuJoCo's qpos, so a non-zero reference position is not supported}} -->
      <joint name="j" ref="0.5"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'pos' of <body> needs 3 numbers, found '0 1'}} -->
    <body name="a" pos="0 1">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'quat' of <body>: 'nan' is not a finite number}} -->
    <body name="a" quat="nan 0 0 1">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'quat' of <body> is zero}} -->
    <body name="a" quat="0 0 0 0">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{<body> has both 'quat' and 'euler'; give one orientation}} -->
    <body name="a" quat="1 0 0 0" euler="0 0 0">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'xyaxes' of <body> is degenerate: its y axis orthogonal to x is shorter than 1e-7 (MuJoCo: "yaxis too small")}} -->
    <body name="a" xyaxes="1 0 0 2 0 0">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'axisangle' of <body> has an axis shorter than 1e-7 (MuJoCo: "axisangle too small")}} -->
    <body name="a" axisangle="0 0 0 1">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- An axis of length 1e-8 is too small for MuJoCo, whatever its direction. -->
<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'axisangle' of <body> has an axis shorter than 1e-7 (MuJoCo: "axisangle too small")}} -->
    <body name="a" axisangle="1e-8 0 0 1">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- The x axis of xyaxes (MuJoCo: "xaxis too small"). -->
<mujoco>
  <worldbody>
    <body name="a">
      <joint/>
      <!-- expected-error @+1 {{attribute 'xyaxes' of <site> is degenerate: its x axis is shorter than 1e-7 (MuJoCo: "xaxis too small")}} -->
      <site name="s" xyaxes="1e-8 0 0 0 1 0"/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- y off x by 1e-8 leaves a remainder MuJoCo counts as zero. -->
<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'xyaxes' of <body> is degenerate: its y axis orthogonal to x is shorter than 1e-7 (MuJoCo: "yaxis too small")}} -->
    <body name="a" xyaxes="1 0 0 1 1e-8 0">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'zaxis' of <site> is shorter than 1e-7 (MuJoCo: "zaxis too small")}} -->
    <site name="s" zaxis="0 0 0"/>
    <body name="a"><joint/></body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'zaxis' of <body> is shorter than 1e-7 (MuJoCo: "zaxis too small")}} -->
    <body name="a" zaxis="0 -9e-8 0">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-note @+1 {{first defined here}} -->
    <body name="a"><joint/></body>
    <!-- expected-error @+1 {{duplicate body name 'a'}} -->
    <body name="a"><joint/></body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <!-- expected-note @+1 {{the world body is named 'world'}} -->
  <worldbody>
    <!-- expected-error @+1 {{duplicate body name 'world'}} -->
    <body name="world"><joint/></body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-note @+1 {{first defined here}} -->
      <joint name="j"/>
      <!-- expected-error @+1 {{duplicate joint name 'j'}} -->
      <joint name="j"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <joint/>
      <!-- expected-note @+1 {{first defined here}} -->
      <site name="s"/>
      <!-- expected-error @+1 {{duplicate site name 's'}} -->
      <site name="s"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <default>
    <default class="arm"/>
  </default>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{unknown default class 'armm'; did you mean 'arm'?}} -->
      <joint class="armm"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <default>
    <!-- expected-note @+1 {{first defined here}} -->
    <default class="arm"/>
    <!-- expected-error @+1 {{default class 'arm' is defined twice}} -->
    <default class="arm"/>
  </default>
  <worldbody><body><joint/></body></worldbody>
</mujoco>

// -----

<mujoco>
  <default>
    <!-- expected-error @+1 {{a nested <default> needs a 'class'}} -->
    <default/>
  </default>
  <worldbody><body><joint/></body></worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{unknown default class 'nope'}} -->
    <body name="a" childclass="nope"><joint/></body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <body name="b">
        <!-- expected-error @+1 {{body 'b' has a free joint but is not a child of the world (MuJoCo allows free joints only there)}} -->
        <freejoint/>
      </body>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{body 'a' has a free joint and other joints; the free joint must be its body's only joint}} -->
      <freejoint/>
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-note @+1 {{the first floating base}} -->
    <body name="a"><freejoint/><body><joint/></body></body>
    <body name="b">
      <!-- expected-error @+1 {{bodies 'a' and 'b' both have free joints; ILK models one floating base}} -->
      <joint type="free"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a"><freejoint/><body><joint/></body></body>
    <!-- expected-error @+1 {{body 'table' is a child of the world beside the floating base 'a'; ILK computes one floating robot (make it a child of the floating base)}} -->
    <body name="table"/>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-warning @+1 {{sites of the world body are ignored beside a floating base: ILK's world frame holds no other frames}} -->
    <site name="origin"/>
    <body name="a"><freejoint/><body><joint/></body></body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{the world body cannot have joints}} -->
    <joint/>
    <body name="a"><joint/></body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{<replicate> (MuJoCo 3) is not read by ILK; write out the bodies it makes}} -->
    <replicate count="2"><body name="a"><joint/></body></replicate>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{<include> needs attribute 'file'}} -->
    <include/>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{cannot include 'Inputs/mjcf/missing.xml': cannot open}} -->
    <include file="Inputs/mjcf/missing.xml"/>
  </worldbody>
</mujoco>

// -----

<!-- Each file is included once (the files include each other). -->
<mujoco>
  <worldbody>
    <include file="Inputs/mjcf/include-a.xml"/>
  </worldbody>
</mujoco>

// -----

<!-- Errors in an included file are located in it. -->
<mujoco>
  <worldbody>
    <include file="Inputs/mjcf/include-bad.xml"/>
  </worldbody>
</mujoco>

// -----

<!-- A body without joints is welded to its parent: a robot with nothing
     that moves has nothing to compute. -->
<mujoco model="statue">
  <!-- expected-error @+1 {{robot 'statue' has no moving joints: its poses are constants, there is no solver to generate}} -->
  <worldbody>
    <body name="a"/>
  </worldbody>
</mujoco>

// -----

<!-- limited="true" without a range is the range 0 0: empty. -->
<mujoco>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' is limited to the range 0 0; MuJoCo needs the lower limit below the upper}} -->
      <joint name="j" limited="true"/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- An explicit limited="auto" is no 'limited': without autolimits a range
     is an error. -->
<mujoco>
  <compiler autolimits="false"/>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' has 'range' but not 'limited'}} -->
      <joint name="j" range="-1 1" limited="auto"/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- One bad joint does not hide the next one's error. -->
<mujoco>
  <compiler autolimits="true"/>
  <worldbody>
    <body name="a">
      <!-- expected-error @+1 {{joint 'j' is limited to the range 2 1}} -->
      <joint name="j" range="2 1"/>
      <!-- expected-error @+1 {{joint 'k' is limited to the range 3 1}} -->
      <joint name="k" range="3 1"/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- y nearly along x leaves no axis (MuJoCo: "yaxis too small"). -->
<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{attribute 'xyaxes' of <body> is degenerate: its y axis orthogonal to x is shorter than 1e-7 (MuJoCo: "yaxis too small")}} -->
    <body name="a" xyaxes="1 1 0 1 1 0">
      <joint/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- A failing body is not recorded: the next one is not a duplicate of it
     (this read out of bounds). -->
<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{unknown default class 'nope'}} -->
    <body childclass="nope"/>
    <body><joint/></body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <default>
    <site type="capsule" fromto="0 0 0 0 0 1"/>
  </default>
  <worldbody>
    <body name="a">
      <joint/>
      <!-- expected-error @+1 {{site 's' has 'fromto' (its own or its class's): ILK does not place sites from 'fromto'; give 'pos' and an orientation}} -->
      <site name="s"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <body name="a">
      <joint/>
      <!-- expected-error @+1 {{<composite> makes bodies and joints that ILK does not generate; write them out}} -->
      <composite type="rope" count="3 1 1"/>
    </body>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{<include> cannot have children}} -->
    <include file="Inputs/mjcf/include-root.xml"><body/></include>
  </worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{cannot include 'Inputs/mjcf': not a regular file}} -->
    <include file="Inputs/mjcf"/>
  </worldbody>
</mujoco>

// -----

<!-- An included file may have any root element (MuJoCo ignores it), and an
     unnamed body is named body<id> unless a body has that name. -->
<mujoco>
  <compiler autolimits="true"/>
  <worldbody>
    <body name="body2"><joint/></body>
    <include file="Inputs/mjcf/include-root.xml"/>
  </worldbody>
</mujoco>

// -----

<!-- Names must be writable as ILK symbols. -->
<mujoco>
  <worldbody>
    <!-- expected-error @+1 {{body name '' must be non-empty printable ASCII without '"' and '\'}} -->
    <body name=""/>
    <body name="b">
      <!-- expected-error @+1 {{joint name 'a\b' must be non-empty printable ASCII without '"' and '\'}} -->
      <joint name="a\b"/>
      <!-- expected-error @+1 {{site name 's"' must be non-empty printable ASCII without '"' and '\'}} -->
      <site name="s&quot;"/>
    </body>
  </worldbody>
</mujoco>

// -----

<!-- An <inertial> needs a mass and one kind of tensor. -->
<mujoco>
  <worldbody><body><joint/>
    <!-- expected-error @+1 {{<inertial> needs 'mass'}} -->
    <inertial pos="0 0 0" diaginertia="1 1 1"/>
  </body></worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody><body><joint/>
    <!-- expected-error @+1 {{<inertial> has both 'diaginertia' and 'fullinertia'}} -->
    <inertial mass="1" diaginertia="1 1 1" fullinertia="1 1 1 0 0 0"/>
  </body></worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody><body><joint/>
    <!-- expected-error @+1 {{<inertial> needs 'diaginertia' or 'fullinertia'}} -->
    <inertial mass="1"/>
  </body></worldbody>
</mujoco>

// -----

<mujoco>
  <worldbody><body><joint/>
    <inertial mass="1" diaginertia="1 1 1"/>
    <!-- expected-error @+1 {{a body has at most one <inertial>}} -->
    <inertial mass="1" diaginertia="1 1 1"/>
  </body></worldbody>
</mujoco>

// -----

<mujoco>
  <!-- expected-error @+1 {{<compiler inertiafromgeom="sometimes">: expected 'auto', 'true' or 'false'}} -->
  <compiler inertiafromgeom="sometimes"/>
  <worldbody><body><joint/></body></worldbody>
</mujoco>
