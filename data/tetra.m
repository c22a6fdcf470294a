# tetra.m - a regular tetrahedron with sparse ids (trim examples)
#
Vertex 10  1 1 1
Vertex 20  1 -1 -1
Vertex 35  -1 1 -1
Vertex 47  -1 -1 1
Face 100  10 35 20
Face 205  10 20 47
Face 311  20 35 47
Face 402  35 10 47
