/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    This file is part of libISPH.

    libISPH is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.

    libISPH is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    (the file LICENSE) for more details.
-------------------------------------------------------------------------------
Class
    Foam::vtk::appendedPolyData

Description
    A .vtp file of vertices in XML appended (raw binary) format, with point
    and cell data arrays, written through OpenFOAM's VTK formatter (as
    vtk::appendRawFormatter, but naming the DataArray format "appended" as
    the VTK file format specifies).  Used by vtkParticleOutput for the
    particles and the mirrors.

\*---------------------------------------------------------------------------*/

#ifndef appendedPolyData_H
#define appendedPolyData_H

#include "foamVtkAppendRawFormatter.H"
#include "foamVtkOutput.H"
#include "fileName.H"

#include <fstream>
#include <functional>
#include <type_traits>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace vtk
{

//- OpenFOAM's appended raw formatter (vtk::formatType::APPEND_BINARY),
//  naming the DataArray format "appended" as the VTK file format
//  specifies (OpenFOAM writes "append": VTK itself only looks for the
//  offset attribute, stricter readers such as meshio want "appended")
class appendedRawFormatter
:
    public appendRawFormatter
{
public:

    explicit appendedRawFormatter(std::ostream& os)
    :
        appendRawFormatter(os)
    {}

    virtual const char* name() const
    {
        return "appended";
    }
};


/*---------------------------------------------------------------------------*\
                     Class appendedPolyData Declaration
\*---------------------------------------------------------------------------*/

//- A .vtp file of vertices in XML appended (raw binary) format, written
//  with OpenFOAM's vtk::formatter.  The XML part is written as the arrays
//  are declared (each DataArray with its offset into the AppendedData);
//  close() then writes the AppendedData, the payload of each array in the
//  order of declaration.  Arrays are referenced, not copied: they must be
//  alive until close().
class appendedPolyData
{
    // Private Data

        std::ofstream os_;

        autoPtr<vtk::formatter> format_;

        //- Number of points (and of vertex cells)
        const label nPoints_;

        //- Writers of the AppendedData, in order of declaration
        std::vector<std::function<void(vtk::formatter&)>> data_;

        //- In the PointData section
        bool inPointData_;


    // Private Member Functions

        vtk::formatter& format()
        {
            return *format_;
        }

        //- Declare a data array of n values of Type; the payload comes later
        template<class Type>
        void declare(const word& name, const UList<Type>& fld)
        {
            typedef typename pTraits<Type>::cmptType cmptType;
            constexpr direction nCmpt = pTraits<Type>::nComponents;

            static_assert
            (
                std::is_same<label, cmptType>::value
             || std::is_floating_point<cmptType>::value,
                "Label and floating-point vector space only"
            );

            uint64_t payLoad = 0;
            if (std::is_same<label, cmptType>::value)
            {
                payLoad = vtk::sizeofData<label, nCmpt>(fld.size());
                format().beginDataArray<label, nCmpt>(name, payLoad);
            }
            else
            {
                payLoad = vtk::sizeofData<float, nCmpt>(fld.size());
                format().beginDataArray<float, nCmpt>(name, payLoad);
            }
            format().endDataArray();

            const UList<Type>* fldPtr = &fld;
            data_.push_back
            (
                [payLoad, fldPtr](vtk::formatter& fmt)
                {
                    fmt.writeSize(payLoad);
                    vtk::writeList(fmt, *fldPtr);
                }
            );
        }


public:

    // Constructors

        //- Open the file and write the header, the TimeValue, the points
        //  and one vertex cell per point
        appendedPolyData
        (
            const fileName& file,
            const std::string& comment,
            const scalar timeValue,
            const UList<vector>& points
        )
        :
            os_(),
            format_(),
            nPoints_(points.size()),
            data_(),
            inPointData_(false)
        {
            mkDir(file.path());
            os_.open(file, std::ios::out | std::ios::binary);

            if (!os_.good())
            {
                FatalErrorInFunction
                    << "Cannot open " << file << " for writing"
                    << exit(FatalError);
            }

            format_.reset(new appendedRawFormatter(os_));

            format()
                .xmlHeader()
                .xmlComment(comment)
                .beginVTKFile<vtk::fileTag::POLY_DATA>();

            // FieldData: TimeValue (one tuple, as vtk::formatter writes it
            // inline, here with its payload appended)
            {
                const uint64_t payLoad = vtk::sizeofData<float>(1);

                format().beginFieldData();
                format().beginDataArray<float, 1, 1>("TimeValue", payLoad);
                format().endDataArray();
                format().endFieldData();

                data_.push_back
                (
                    [payLoad, timeValue](vtk::formatter& fmt)
                    {
                        fmt.writeSize(payLoad);
                        fmt.write(timeValue);
                    }
                );
            }

            format().tag
            (
                vtk::fileTag::PIECE,
                vtk::fileAttr::NUMBER_OF_POINTS, nPoints_,
                vtk::fileAttr::NUMBER_OF_VERTS, nPoints_
            );

            // Points
            {
                const uint64_t payLoad = vtk::sizeofData<float, 3>(nPoints_);

                format().tag(vtk::fileTag::POINTS);
                format().beginDataArray<float, 3>
                (
                    vtk::dataArrayAttr::POINTS,
                    payLoad
                );
                format().endDataArray();
                format().endTag(vtk::fileTag::POINTS);

                const UList<vector>* ptsPtr = &points;
                data_.push_back
                (
                    [payLoad, ptsPtr](vtk::formatter& fmt)
                    {
                        fmt.writeSize(payLoad);
                        vtk::writeList(fmt, *ptsPtr);
                    }
                );
            }

            // Verts: point i is cell i (connectivity i, offsets i+1)
            {
                const uint64_t payLoad = vtk::sizeofData<label>(nPoints_);
                const label n = nPoints_;

                format().tag(vtk::fileTag::VERTS);

                format().beginDataArray<label>
                (
                    vtk::dataArrayAttr::CONNECTIVITY,
                    payLoad
                );
                format().endDataArray();
                data_.push_back
                (
                    [payLoad, n](vtk::formatter& fmt)
                    {
                        fmt.writeSize(payLoad);
                        vtk::writeIdentity(fmt, n);
                    }
                );

                format().beginDataArray<label>
                (
                    vtk::dataArrayAttr::OFFSETS,
                    payLoad
                );
                format().endDataArray();
                data_.push_back
                (
                    [payLoad, n](vtk::formatter& fmt)
                    {
                        fmt.writeSize(payLoad);
                        vtk::writeIdentity(fmt, n, 1);
                    }
                );

                format().endTag(vtk::fileTag::VERTS);
            }
        }


    //- Destructor: finish the file if close() was not called
    ~appendedPolyData()
    {
        close();
    }


    // Member Functions

        //- Declare a point data array (one value per point)
        template<class Type>
        void pointData(const word& name, const UList<Type>& fld)
        {
            if (fld.size() != nPoints_)
            {
                FatalErrorInFunction
                    << "Field " << name << " has " << fld.size()
                    << " values for " << nPoints_ << " points"
                    << abort(FatalError);
            }

            if (!inPointData_)
            {
                format().beginPointData();
                inPointData_ = true;
            }

            declare(name, fld);
        }

        //- Write the XML end and the AppendedData, close the file
        void close()
        {
            if (!format_)
            {
                return;
            }

            if (inPointData_)
            {
                format().endPointData();
                inPointData_ = false;
            }

            format().endPiece();
            format().endTag(vtk::fileTag::POLY_DATA);

            format().beginAppendedData();
            for (const auto& writer : data_)
            {
                writer(format());
            }
            format().endAppendedData();

            format().endVTKFile();

            format_.clear();
            data_.clear();
            os_.close();
        }
};

} // End namespace vtk
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
