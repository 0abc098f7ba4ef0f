<?xml version="1.0" ?>
<!-- Two point agents swap the ends of the middle row of data/roadmaps/lattice.graphml
     (Continuous-CBS task format: vertex ids in the GraphML's node order). -->
<root>
    <agent start_id="4" goal_id="7"/>
    <agent start_id="7" goal_id="4"/>
</root>
