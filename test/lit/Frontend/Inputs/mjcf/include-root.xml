<!-- Included by mjcf-errors.xml: <mujocoinclude>, as many models write it. -->
<mujocoinclude>
  <body><joint/></body>
</mujocoinclude>
