//! Rays, surfaces and the mapping from 3D hits to texture coordinates.
