// libdem -- what a contact sub-model sees of one pair, and what it returns.
//
// The per-pair arithmetic uses P3, three plain doubles, instead of Eigen's Vec3: in this
// 3-vector code Eigen's 2+1 packet shuffling and the traffic of Vec3 temporaries were about
// two thirds of the hot loop's instructions (benchmarks/dem/README.md, "Optimisation").
// Every P3 operation spells out the component order Eigen uses for a Vec3 (sums left to
// right, no FMA), so the results are the same bit for bit as the Eigen formulation.
#pragma once

#include "dem/Types.hpp"

namespace dem {

struct P3 {
    double x, y, z;
    static P3 zero() { return {0.0, 0.0, 0.0}; }
    Vec3 vec() const { return Vec3(x, y, z); }
};

DEM_ALWAYS_INLINE P3 operator+(const P3& a, const P3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
DEM_ALWAYS_INLINE P3 operator-(const P3& a, const P3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
DEM_ALWAYS_INLINE P3 operator*(double s, const P3& a) { return {s * a.x, s * a.y, s * a.z}; }
DEM_ALWAYS_INLINE P3 operator-(const P3& a) { return {-a.x, -a.y, -a.z}; }
DEM_ALWAYS_INLINE P3 operator/(const P3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
DEM_ALWAYS_INLINE P3& operator+=(P3& a, const P3& b) { a = a + b; return a; }
DEM_ALWAYS_INLINE P3& operator-=(P3& a, const P3& b) { a = a - b; return a; }
DEM_ALWAYS_INLINE double dot(const P3& a, const P3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
DEM_ALWAYS_INLINE double squaredNorm(const P3& a) { return dot(a, a); }
DEM_ALWAYS_INLINE P3 cross(const P3& a, const P3& b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
DEM_ALWAYS_INLINE P3 load(const Vec3& v) { return {v[0], v[1], v[2]}; }
DEM_ALWAYS_INLINE void store(const P3& a, Vec3& v)
{
    v[0] = a.x;
    v[1] = a.y;
    v[2] = a.z;
}

// Reduced mass m* of a pair from the contact masses' inverses (0 for members of constrained
// rigid groups) and the particle masses
inline double effectiveMass(double invA, double invB, double mA, double mB)
{
    const double s = invA + invB;
    if (s > 0.0) return 1.0 / s;        // m* = m_i m_j/(m_i + m_j)
    return mA * mB / (mA + mB);         // two constrained bodies: use the member masses
}

// Kinematics of one pair (particle i with particle j, or with a wall).
struct PairKinematics {
    P3 n;            // unit normal pointing from j to i (wall: the wall normal)
    double gap;      // surface gap zeta_n (negative = overlap)
    double Reff;     // R* (wall: R_i)
    double meff;     // m* (wall: m_i)
    P3 vrel;         // v_i - v_j (wall: v_i - V_wall)
    P3 wi, wj;       // angular velocities (wall: wj = 0)
    double Ri, Rj;   // radii (wall: Rj = 0)
    bool wall;
    double rhoP, D;  // density and diameter of the pair (only where a damping asks: needsPairDensity)
    double lubricationStep;   // the DEM step by which lubrication integration automatic judges a
                              // pair stiff (ForceLoopOptions::lubricationStep; 0: none given)
};

// Result: forces on i (j gets the opposite), torques on i and j.
struct PairForces {
    double fn = 0.0;          // normal contact force along n (positive = repulsive)
    P3 ft = P3::zero();       // tangential contact force
    double flub = 0.0;        // lubrication force along n
    P3 ti = P3::zero(), tj = P3::zero();
    ContactStatus status = ContactStatus::Lubrication;
    bool touching = false;
    bool withholdsHydrodynamics = false;   // B17 eq. 22: a collision above St_crit (DampingModelBase)
};

} // namespace dem
