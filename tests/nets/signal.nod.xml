<nodes>
  <node id="C" x="0" y="0" type="traffic_light"/>
  <node id="W" x="-300" y="0"/>
  <node id="E" x="300" y="0" type="priority"/>
  <node id="N" x="0" y="300"/>
  <node id="S" x="0" y="-300"/>
  <node id="F" x="600" y="0"/>
  <node id="Q" x="300" y="-300"/>
</nodes>
