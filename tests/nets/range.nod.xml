<nodes>
  <node id="n0" x="0" y="0"/>
  <node id="n1" x="500" y="0"/>
  <node id="n2" x="1500" y="0"/>
  <node id="n3" x="2000" y="0"/>
  <node id="m" x="1000" y="866.025404"/>
  <node id="z0" x="0" y="3000"/>
  <node id="z1" x="100" y="3000"/>
</nodes>
