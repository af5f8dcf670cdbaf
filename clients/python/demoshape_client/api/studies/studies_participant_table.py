from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error_out import ErrorOut
from ...models.participant_table import ParticipantTable
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    slug: str,
    *,
    reveal: bool | Unset = False,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["reveal"] = reveal


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/studies/{slug}/participants".format(slug=quote(str(slug), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorOut | ParticipantTable | None:
    if response.status_code == 200:
        response_200 = ParticipantTable.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ErrorOut | ParticipantTable]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    slug: str,
    *,
    client: AuthenticatedClient,
    reveal: bool | Unset = False,

) -> Response[ErrorOut | ParticipantTable]:
    """ Participant Table

     Every participant with the server's count, their episodes' outcomes (the learning curve) and their
    times;
    the study's rules are applied as of now first (a participant who left stays idle and is screened
    out).

    Args:
        slug (str): the study's slug
        reveal (bool | Unset): show the panel ids themselves, not their SHA-256 prefix Default:
            False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | ParticipantTable]
     """


    kwargs = _get_kwargs(
        slug=slug,
reveal=reveal,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    slug: str,
    *,
    client: AuthenticatedClient,
    reveal: bool | Unset = False,

) -> ErrorOut | ParticipantTable | None:
    """ Participant Table

     Every participant with the server's count, their episodes' outcomes (the learning curve) and their
    times;
    the study's rules are applied as of now first (a participant who left stays idle and is screened
    out).

    Args:
        slug (str): the study's slug
        reveal (bool | Unset): show the panel ids themselves, not their SHA-256 prefix Default:
            False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | ParticipantTable
     """


    return sync_detailed(
        slug=slug,
client=client,
reveal=reveal,

    ).parsed

async def asyncio_detailed(
    slug: str,
    *,
    client: AuthenticatedClient,
    reveal: bool | Unset = False,

) -> Response[ErrorOut | ParticipantTable]:
    """ Participant Table

     Every participant with the server's count, their episodes' outcomes (the learning curve) and their
    times;
    the study's rules are applied as of now first (a participant who left stays idle and is screened
    out).

    Args:
        slug (str): the study's slug
        reveal (bool | Unset): show the panel ids themselves, not their SHA-256 prefix Default:
            False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | ParticipantTable]
     """


    kwargs = _get_kwargs(
        slug=slug,
reveal=reveal,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    slug: str,
    *,
    client: AuthenticatedClient,
    reveal: bool | Unset = False,

) -> ErrorOut | ParticipantTable | None:
    """ Participant Table

     Every participant with the server's count, their episodes' outcomes (the learning curve) and their
    times;
    the study's rules are applied as of now first (a participant who left stays idle and is screened
    out).

    Args:
        slug (str): the study's slug
        reveal (bool | Unset): show the panel ids themselves, not their SHA-256 prefix Default:
            False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | ParticipantTable
     """


    return (await asyncio_detailed(
        slug=slug,
client=client,
reveal=reveal,

    )).parsed
