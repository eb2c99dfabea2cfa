<?xml version="1.0"?>
<!-- avsim: a direct thruster (the engine's thrust along the thruster axis, turned by the reverser). -->
<direct name="Direct">
</direct>
