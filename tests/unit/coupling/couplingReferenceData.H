/*---------------------------------------------------------------------------*\
  slurryFoam: reference data of the coupling unit tests, embedded verbatim
  (the build and the tests must not depend on files outside the tree).

  Source: slurryFoam shared validation reference (reference/validation.md
  section 5 and reference/data/), copied unchanged here and, as files, in
  tests/unit/coupling/data/:
    - difelice_chi_richardson_zaki.csv: Di Felice (1994) chi(Re) and the
      Richardson-Zaki (1954) and Garside & Al-Dibouni (1977) exponents,
      computed from the correlations, 4 decimals;
    - terminal_velocity_examples.csv: single-sphere terminal velocities,
      Stokes and Dallavalle (closed form), g = 9.81, 4-5 significant
      figures.  Illustrative cases, not from a paper.
  The values are printed rounded, so a test can only ask for agreement to
  half a unit of the last printed digit (halfUlp below).
\*---------------------------------------------------------------------------*/

#ifndef couplingReferenceData_H
#define couplingReferenceData_H

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace slurryTest
{

//- reference/data/difelice_chi_richardson_zaki.csv
inline const char* chiRichardsonZakiCsv()
{
    return R"csv(# Computed here: Di Felice (1994) exponent chi(Re)=3.7-0.65*exp(-(1.5-log10 Re)^2/2) (log base 10, Re based on superficial slip eps*|u-v|*d*rho/mu) and Richardson-Zaki (1954) n(Re_t) without wall correction (d/D->0): 4.65 (Re<0.2); 4.35 Re^-0.03 (0.2-1); 4.45 Re^-0.1 (1-500); 2.39 (>500); Garside & Al-Dibouni (1977): (5.1-n)/(n-2.7)=0.1 Re^0.9
Re,chi_DiFelice,n_RichardsonZaki,n_GarsideAlDibouni
0.001,3.7000,4.6500,5.0995
0.01,3.6986,4.6500,5.0962
0.1,3.6714,4.6500,5.0702
0.2,3.6421,4.5652,5.0449
0.5,3.5716,4.4414,4.9779
1,3.4890,4.4500,4.8818
2,3.3832,4.1520,4.7226
5,3.2284,3.7885,4.3834
10,3.1264,3.5348,4.0375
31.6,3.0500,3.1506,3.4414
50,3.0627,3.0093,3.2478
100,3.1264,2.8078,3.0283
200,3.2284,2.6197,2.8879
500,3.3832,2.3900,2.7862
1000,3.4890,2.3900,2.7469
10000,3.6714,2.3900,2.7060
)csv";
}


//- reference/data/terminal_velocity_examples.csv
inline const char* terminalVelocityCsv()
{
    return R"csv(# Computed here: single-sphere terminal velocity, Stokes v=(rhop-rhof) g d^2/(18 mu) vs Dallavalle Cd=(0.63+4.8/sqrt(Re))^2 solved in closed form: 0.63 Re + 4.8 sqrt(Re) = sqrt(4 Ar/3), Ar=rhof(rhop-rhof) g d^3/mu^2, g=9.81. Cases are illustrative, not from a paper.
case,d_m,rho_p,rho_f,mu_Pa_s,Ar,Re_t_Dallavalle,v_t_Dallavalle_m_s,v_t_Stokes_m_s,Re_Stokes
glass 1mm in water,0.001,2500,1000,0.001,14715,134.1,0.1341,0.8175,817.5
glass 0.1mm in water,0.0001,2500,1000,0.001,14.715,0.69215,0.0069215,0.008175,0.8175
glass 1mm in water-glycerol mu=0.05,0.001,2500,1150,0.05,6.092,0.30641,0.013322,0.014715,0.33845
steel 5mm in water,0.005,7800,1000,0.001,8.3385e+06,4766.6,0.95332,92.65,4.6325e+05
ore 0.1mm rho2700 in water,0.0001,2700,1000,0.001,16.677,0.77548,0.0077548,0.009265,0.9265
ore 1mm rho2700 in slurry-like mu=0.05 rho1300,0.001,2700,1300,0.05,7.1417,0.35548,0.013672,0.01526,0.39676
)csv";
}


//- Rows of a CSV text as strings: comment lines ('#') and the header row
//  dropped
inline std::vector<std::vector<std::string>> csvRows(const char* text)
{
    std::vector<std::vector<std::string>> rows;
    std::istringstream is(text);
    std::string line;
    bool header = true;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        if (header)
        {
            header = false;
            continue;
        }
        std::vector<std::string> row;
        std::istringstream ls(line);
        std::string cell;
        while (std::getline(ls, cell, ','))
        {
            row.push_back(cell);
        }
        rows.push_back(row);
    }
    return rows;
}


inline double toDouble(const std::string& s)
{
    return std::strtod(s.c_str(), nullptr);
}


//- Half a unit of the last printed digit of a number written as s
//  (e.g. "0.1341" -> 5e-5, "4766.6" -> 0.05, "8.3385e+06" -> 50)
inline double halfUlp(const std::string& s)
{
    int exponent = 0;
    std::string mantissa = s;
    const std::size_t e = s.find_first_of("eE");
    if (e != std::string::npos)
    {
        exponent = std::atoi(s.c_str() + e + 1);
        mantissa = s.substr(0, e);
    }
    const std::size_t dot = mantissa.find('.');
    const int decimals =
        dot == std::string::npos ? 0 : int(mantissa.size() - dot - 1);
    return 0.5*std::pow(10.0, exponent - decimals);
}

} // End namespace slurryTest

#endif

// ************************************************************************* //
