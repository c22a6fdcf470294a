# gaps.m - an octahedron as real .m files are written: vertex ids with
# gaps, attributes, comments between records, Corner and Edge records.
# Tests the record readers of <trim/test/xmview.h>.
Vertex 2  1 0 0 {normal=(1 0 0)}
Vertex 3  -1 0 0
# a comment between vertices
Vertex 5  0 1 0
Vertex 6  0 -1 0 {rgb=(1 0 0)}
Vertex 9  0 0 1
Vertex 10  0 0 -1

Face 1  2 5 9
Face 2  5 3 9 {rgb=(0 1 0)}
Face 3  3 6 9
Face 4  6 2 9
# faces need not start at 1 or be contiguous
Face 10  5 2 10
Face 11  3 5 10
Face 12  6 3 10
Face 13  2 6 10
Corner 2 1 {normal=(1 0 0)}
Edge 2 5 {sharp}
