<edges>
  <edge id="e0" from="n0" to="n1" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-e0" from="n1" to="n0" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="e1" from="n1" to="n2" numLanes="1" speed="2.0" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-e1" from="n2" to="n1" numLanes="1" speed="2.0" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="e2" from="n2" to="n3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-e2" from="n3" to="n2" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="d1" from="n1" to="m" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-d1" from="m" to="n1" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="d2" from="m" to="n2" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-d2" from="n2" to="m" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="z" from="z0" to="z1" numLanes="1" speed="5.0" allow="pedestrian"/>
  <edge id="-z" from="z1" to="z0" numLanes="1" speed="5.0" allow="pedestrian"/>
</edges>
