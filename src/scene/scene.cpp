namespace phong {}
