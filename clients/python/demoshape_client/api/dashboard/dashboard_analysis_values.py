from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error_out import ErrorOut
from ...models.figure_out import FigureOut
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    analysis_id: str,
    *,
    radius: float | None | Unset = UNSET,
    maze: str | Unset = 'fig3',
    scale: float | Unset = 1.0,
    offset: float | Unset = 0.0,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_radius: float | None | Unset
    if isinstance(radius, Unset):
        json_radius = UNSET
    else:
        json_radius = radius
    params["radius"] = json_radius

    params["maze"] = maze

    params["scale"] = scale

    params["offset"] = offset


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/figures/analysis/{analysis_id}/values".format(analysis_id=quote(str(analysis_id), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorOut | FigureOut | None:
    if response.status_code == 200:
        response_200 = FigureOut.from_dict(response.json())



        return response_200

    if response.status_code == 401:
        response_401 = ErrorOut.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = ErrorOut.from_dict(response.json())



        return response_403

    if response.status_code == 404:
        response_404 = ErrorOut.from_dict(response.json())



        return response_404

    if response.status_code == 422:
        response_422 = ErrorOut.from_dict(response.json())



        return response_422

    if response.status_code == 500:
        response_500 = ErrorOut.from_dict(response.json())



        return response_500

    if response.status_code == 503:
        response_503 = ErrorOut.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ErrorOut | FigureOut]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    analysis_id: str,
    *,
    client: AuthenticatedClient,
    radius: float | None | Unset = UNSET,
    maze: str | Unset = 'fig3',
    scale: float | Unset = 1.0,
    offset: float | Unset = 0.0,

) -> Response[ErrorOut | FigureOut]:
    """ The value V that L predicts over a shipped maze

    Args:
        analysis_id (str):
        radius (float | None | Unset):
        maze (str | Unset):  Default: 'fig3'.
        scale (float | Unset):  Default: 1.0.
        offset (float | Unset):  Default: 0.0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | FigureOut]
     """


    kwargs = _get_kwargs(
        analysis_id=analysis_id,
radius=radius,
maze=maze,
scale=scale,
offset=offset,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    analysis_id: str,
    *,
    client: AuthenticatedClient,
    radius: float | None | Unset = UNSET,
    maze: str | Unset = 'fig3',
    scale: float | Unset = 1.0,
    offset: float | Unset = 0.0,

) -> ErrorOut | FigureOut | None:
    """ The value V that L predicts over a shipped maze

    Args:
        analysis_id (str):
        radius (float | None | Unset):
        maze (str | Unset):  Default: 'fig3'.
        scale (float | Unset):  Default: 1.0.
        offset (float | Unset):  Default: 0.0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | FigureOut
     """


    return sync_detailed(
        analysis_id=analysis_id,
client=client,
radius=radius,
maze=maze,
scale=scale,
offset=offset,

    ).parsed

async def asyncio_detailed(
    analysis_id: str,
    *,
    client: AuthenticatedClient,
    radius: float | None | Unset = UNSET,
    maze: str | Unset = 'fig3',
    scale: float | Unset = 1.0,
    offset: float | Unset = 0.0,

) -> Response[ErrorOut | FigureOut]:
    """ The value V that L predicts over a shipped maze

    Args:
        analysis_id (str):
        radius (float | None | Unset):
        maze (str | Unset):  Default: 'fig3'.
        scale (float | Unset):  Default: 1.0.
        offset (float | Unset):  Default: 0.0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | FigureOut]
     """


    kwargs = _get_kwargs(
        analysis_id=analysis_id,
radius=radius,
maze=maze,
scale=scale,
offset=offset,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    analysis_id: str,
    *,
    client: AuthenticatedClient,
    radius: float | None | Unset = UNSET,
    maze: str | Unset = 'fig3',
    scale: float | Unset = 1.0,
    offset: float | Unset = 0.0,

) -> ErrorOut | FigureOut | None:
    """ The value V that L predicts over a shipped maze

    Args:
        analysis_id (str):
        radius (float | None | Unset):
        maze (str | Unset):  Default: 'fig3'.
        scale (float | Unset):  Default: 1.0.
        offset (float | Unset):  Default: 0.0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | FigureOut
     """


    return (await asyncio_detailed(
        analysis_id=analysis_id,
client=client,
radius=radius,
maze=maze,
scale=scale,
offset=offset,

    )).parsed
