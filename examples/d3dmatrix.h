// Direct3D 9's matrix, with d3d9types.h's name and memory layout (the real
// header is not on Linux): row vectors, stored row by row, translation in
// _41, _42, _43 -- the same memory as a column-major matrix for column vectors.
#pragma once

typedef struct _D3DMATRIX {
    union {
        struct {
            float _11, _12, _13, _14;
            float _21, _22, _23, _24;
            float _31, _32, _33, _34;
            float _41, _42, _43, _44;
        };
        float m[4][4];
    };
} D3DMATRIX;
