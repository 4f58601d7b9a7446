<edges>
  <edge id="wc" from="W" to="C" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-wc" from="C" to="W" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="ce" from="C" to="E" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-ce" from="E" to="C" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="nc" from="N" to="C" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-nc" from="C" to="N" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="sc" from="S" to="C" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-sc" from="C" to="S" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="ef" from="E" to="F" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-ef" from="F" to="E" priority="3" numLanes="1" speed="13.89" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="qe" from="Q" to="E" numLanes="1" speed="8.33" priority="1" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
  <edge id="-qe" from="E" to="Q" numLanes="1" speed="8.33" priority="1" allow="passenger bicycle scooter delivery" sidewalkWidth="2.0"/>
</edges>
