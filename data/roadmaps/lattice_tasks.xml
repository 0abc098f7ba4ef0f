<?xml version="1.0" ?>
<!-- Three agents on data/roadmaps/lattice.graphml (Continuous-CBS task format: vertex ids in
     the GraphML's node order). Agents 0 and 1 swap ends of the middle row. -->
<root>
    <agent start_id="4" goal_id="7"/>
    <agent start_id="7" goal_id="4"/>
    <agent start_id="0" goal_id="11"/>
</root>
